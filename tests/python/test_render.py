"""Scene.render: the command line's image bit for bit, and its arguments checked."""
import numpy as np
import pytest

import haze


def cli_image(haze_cli, tmp_path, scene, *args):
    out = tmp_path / "cli.pfm"
    haze_cli("render", scene, "-o", out, "-q", *args)
    return haze.read_image(out)


def test_volpath_equals_the_command_line(haze_cli, tmp_path, fog_box_file):
    scene = haze.load(fog_box_file, defines={"res": 20})
    image = scene.render(spp=6, seed=7)
    assert image.dtype == np.float32 and image.shape == (20, 20, 3)
    assert image.mean() > 0
    expected = cli_image(haze_cli, tmp_path, fog_box_file, "-D", "res=20", "--spp", "6",
                         "--seed", "7")
    assert np.array_equal(image, expected)
    # Another seed is another image; the same seed on one thread is the same image.
    assert not np.array_equal(scene.render(spp=6, seed=8), image)
    assert np.array_equal(scene.render(spp=6, seed=7, threads=1), image)


def test_photon_mapper_with_parameters_equals_the_command_line(haze_cli, tmp_path, source):
    path = source / "scenes" / "smoky-cornell.xml"
    params = {"volumeEstimate": "beam", "causticPhotons": 0, "globalPhotons": 20000,
              "volumePhotons": 20000, "radiusScale": 1.5, "hideEmitters": False}
    scene = haze.load(path, defines={"res": 24, "spp": 2})
    image = scene.render(integrator="photonmapper", params=params, seed=3)
    expected = cli_image(haze_cli, tmp_path, path, "-D", "res=24", "-D", "spp=2",
                         "--integrator", "photonmapper", "-P", "volumeEstimate=beam",
                         "-P", "causticPhotons=0", "-P", "globalPhotons=20000",
                         "-P", "volumePhotons=20000", "-P", "radiusScale=1.5",
                         "-P", "hideEmitters=false", "--seed", "3")
    assert np.array_equal(image, expected)
    stats = scene.last_stats
    assert stats["integrator"] == "photonmapper" and stats["spp"] == 2
    # The scene's own integrator is untouched by a render's replacement.
    assert scene.info()["integrator"] == "volpath"


def test_defines_as_python_values(fog_box_file):
    # A number define reads as its text would: {"sigma": 0.5} is -D sigma=0.5.
    a = haze.load(fog_box_file, defines={"sigma": 0.5, "res": 8})
    b = haze.load(fog_box_file, defines={"sigma": "0.5", "res": "8"})
    assert a.info()["media"][0]["sigma_s"] == (0.5, 0.5, 0.5)
    assert np.array_equal(a.render(spp=2), b.render(spp=2))
    with pytest.raises(TypeError, match="defines\\['sigma'\\]"):
        haze.load(fog_box_file, defines={"sigma": [0.5]})


def test_timed_render_and_size(fog_box_file):
    scene = haze.load(fog_box_file, size=(16, 12))
    assert (scene.width, scene.height) == (16, 12)
    image = scene.render(time=0.3)
    assert image.shape == (12, 16, 3)
    assert scene.last_stats["passes"] >= 1 and np.isfinite(image).all()


@pytest.mark.parametrize("kwargs, match", [
    ({"spp": 0}, "spp must be in"),
    ({"time": -1.0}, "time must be a positive"),
    ({"time": float("nan")}, "time must be a positive"),
    ({"threads": 0}, "threads must be >= 1"),
    ({"seed": -1}, "seed must be an integer"),
    ({"params": {"maxDepth": float("inf")}}, "must be finite"),
])
def test_bad_render_arguments_raise_value_error(fog_box_file, kwargs, match):
    with pytest.raises(ValueError, match=match):
        haze.load(fog_box_file).render(**kwargs)


def test_bad_integrator_parameters_raise_scene_error(fog_box_file):
    scene = haze.load(fog_box_file)
    with pytest.raises(haze.SceneError, match="unknown parameter 'nosuch'") as e:
        scene.render(spp=1, params={"nosuch": 1})
    assert e.value.file == "params['nosuch']"
    with pytest.raises(haze.SceneError, match="must be an integer \\(found a string\\)"):
        scene.render(spp=1, params={"maxDepth": "deep"})
    with pytest.raises(haze.SceneError, match="unknown integrator"):
        scene.render(spp=1, integrator="nosuch")
    with pytest.raises(TypeError, match="params\\['maxDepth'\\]"):
        scene.render(spp=1, params={"maxDepth": None})


def test_info_and_integrator_parameters(fog_box_file, source):
    info = haze.load(fog_box_file).info()
    assert info["width"] == 24 and info["spp"] == 4 and info["camera_medium"] == "fog"
    assert info["media"] == [{
        "id": "fog", "type": "homogeneous", "description": info["media"][0]["description"],
        "sigma_s": (0.3, 0.3, 0.3), "sigma_a": (0.05, 0.05, 0.05), "g": None,
        "phase": "isotropic"}]
    assert [s["type"] for s in info["shapes"]] == ["cube"]
    assert info["bounds"] == ((-2.0, -2.0, -2.0), (2.0, 2.0, 2.0))
    scene = haze.load(source / "scenes" / "smoky-cornell.xml")
    p = scene.integrator_parameters("photonmapper", params={"volumeEstimate": "beams"})
    assert p["volumeEstimate"] == "beams" and p["globalPhotons"] == 250000
    assert p["hideEmitters"] is False and p["radiusScale"] == pytest.approx(0.7)  # a float
    assert p["stepSize"] == 0  # "0 (automatic)" in haze info
    assert scene.integrator_parameters()["maxDepth"] == -1  # the scene's volpath
