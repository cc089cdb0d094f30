"""The common form of a Mitsuba 3 script, on haze: `import haze as mi`.

    import haze as mi
    mi.set_variant("scalar_rgb")
    scene = mi.load_file("scene.xml", spp=64)        # keyword arguments: the file's $names
    image = mi.render(scene, spp=64, seed=1)         # a float32 numpy array (h, w, 3)
    mi.util.write_bitmap("out.png", image)           # sRGB .png, linear .exr / .pfm / .hdr
    mi.Bitmap(image).write("out.exr")

What maps to what is in docs/python.md. haze renders RGB on the CPU and does not
differentiate: the RGB variants all render the same image here, and a spectral,
polarized, monochrome or differentiable variant is refused with a ValueError naming the
one to use.
"""
import types as _types

import numpy as _np

from ._haze import load as _load, read_image as _read_image, write_image as _write_image

_RGB_VARIANTS = ("scalar_rgb", "llvm_rgb", "cuda_rgb")
_variant = None


def variants():
    """The variants set_variant accepts: Mitsuba 3's RGB ones, which haze renders alike."""
    return list(_RGB_VARIANTS)


def set_variant(*names):
    """Chooses the first of `names` haze can honour (Mitsuba's order of preference)."""
    global _variant
    for name in names:
        if name in _RGB_VARIANTS:
            _variant = name
            return
    refused = ", ".join("'%s'" % n for n in names) or "no variant"
    why = []
    for n in names:
        if "_ad_" in n:
            why.append("'%s' is differentiable: haze renders images, not their derivatives" % n)
        elif "spectral" in n:
            why.append("'%s' is spectral: haze renders RGB (spectra in a scene are converted "
                       "to RGB at load, as Mitsuba's RGB variants do)" % n)
        elif "polarized" in n:
            why.append("'%s' is polarized: haze tracks no polarization" % n)
        elif "mono" in n:
            why.append("'%s' is monochrome: haze renders RGB" % n)
        else:
            why.append("'%s' is not a Mitsuba 3 variant haze knows" % n)
    raise ValueError("set_variant(%s): %s; use 'scalar_rgb'" % (refused, "; ".join(why)))


def variant():
    """The variant set_variant chose, or None."""
    return _variant


def load_file(path, parallel=True, optimize=True, **params):
    """Loads a scene file; keyword arguments replace the file's <default> values (its
    $names), as in Mitsuba 3. `parallel` and `optimize` are accepted and change nothing."""
    del parallel, optimize
    return _load(path, defines=params)


def render(scene, params=None, sensor=0, integrator=None, seed=0, seed_grad=0, spp=0,
           spp_grad=0):
    """Renders the scene's first sensor: a float32 numpy array (height, width, 3) of linear
    radiance. spp 0 takes the scene's sample count, as in Mitsuba 3."""
    del seed_grad, spp_grad
    if params is not None:
        raise ValueError("render(params=...): haze has no differentiable scene parameters; "
                         "load the scene with the values instead (load_file(path, name=value))")
    if sensor != 0:
        raise ValueError("render(sensor=%r): haze renders a scene's first sensor" % (sensor,))
    if integrator is not None and not isinstance(integrator, str):
        raise ValueError("render(integrator=...): give the integrator's name "
                         "(e.g. 'volpath' or 'photonmapper')")
    return scene.render(integrator=integrator, spp=spp if spp else None, seed=seed)


class Bitmap:
    """An image: Bitmap(array) or Bitmap(path). np.array(bitmap) is its pixels;
    write(path) writes them as haze.write_image does."""

    def __init__(self, data):
        if isinstance(data, (str, bytes)) or hasattr(data, "__fspath__"):
            self._pixels = _read_image(data)
        else:
            self._pixels = _np.ascontiguousarray(data, dtype=_np.float32)

    def write(self, path):
        _write_image(path, self._pixels)

    def size(self):
        """(width, height), as Mitsuba's."""
        return (self._pixels.shape[1], self._pixels.shape[0])

    def channel_count(self):
        return 1 if self._pixels.ndim == 2 else self._pixels.shape[2]

    def __array__(self, dtype=None):
        return self._pixels if dtype is None else self._pixels.astype(dtype)

    def __repr__(self):
        return "Bitmap[size=%s, channels=%d]" % (self.size(), self.channel_count())


def _write_bitmap(filename, data, write_async=True):
    """Writes an image: sRGB 8-bit .png, linear .exr / .pfm / .hdr."""
    del write_async
    _write_image(filename, _np.ascontiguousarray(_np.asarray(data), dtype=_np.float32))


util = _types.ModuleType("haze.util", "Mitsuba 3's mi.util functions that haze has.")
util.write_bitmap = _write_bitmap
