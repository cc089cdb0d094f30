"""Mitsuba 3's script API on haze (`import haze as mi`, haze/mitsuba.py): a script's
common form runs and gives the command line's image; what haze cannot honour is a
ValueError naming the alternative."""
import subprocess
import sys

import numpy as np
import pytest

import haze
import haze as mi

SCRIPT = """
import sys
import haze as mi
mi.set_variant('scalar_rgb')
scene = mi.load_file(sys.argv[1], res=16)
img = mi.render(scene, spp=4, seed=3)
mi.util.write_bitmap(sys.argv[2] + '.png', img)
mi.util.write_bitmap(sys.argv[2] + '.exr', img)
mi.Bitmap(img).write(sys.argv[2] + '-bitmap.exr')
print(type(img).__name__, img.shape, img.dtype)
"""


def test_a_mitsuba3_script_runs_and_gives_the_command_lines_image(haze_cli, tmp_path, fog_box_file):
    out = tmp_path / "img"
    script = tmp_path / "script.py"
    script.write_text(SCRIPT)
    r = subprocess.run([sys.executable, str(script), str(fog_box_file), str(out)],
                       capture_output=True, text=True, check=True)
    assert r.stdout.strip() == "ndarray (16, 16, 3) float32"
    haze_cli("render", fog_box_file, "-D", "res=16", "--spp", "4", "--seed", "3", "-q",
             "-o", tmp_path / "cli.exr")
    expected = haze.read_image(tmp_path / "cli.exr")
    for name in ("img.exr", "img-bitmap.exr"):
        assert np.array_equal(haze.read_image(tmp_path / name), expected)
    assert (tmp_path / "img.png").stat().st_size > 0


def test_variants_haze_cannot_honour_are_refused():
    mi.set_variant("llvm_ad_rgb", "scalar_rgb")  # the first that haze can honour
    assert mi.variant() == "scalar_rgb"
    for name, why in [("scalar_spectral", "spectral"), ("llvm_ad_rgb", "differentiable"),
                      ("scalar_rgb_polarized", "polarized"), ("scalar_mono", "monochrome")]:
        with pytest.raises(ValueError, match=why + ".*use 'scalar_rgb'"):
            mi.set_variant(name)
    assert "scalar_rgb" in mi.variants()


def test_render_arguments(fog_box_file):
    scene = mi.load_file(str(fog_box_file), res=8)
    # spp 0 is the scene's sample count (4), as in Mitsuba 3.
    assert np.array_equal(mi.render(scene, seed=2), scene.render(spp=4, seed=2))
    with pytest.raises(ValueError, match="sensor"):
        mi.render(scene, sensor=1)
    with pytest.raises(ValueError, match="differentiable"):
        mi.render(scene, params={"x": 1})
    bitmap = mi.Bitmap(np.ones((3, 5, 3)))
    assert bitmap.size() == (5, 3) and np.asarray(bitmap).dtype == np.float32
