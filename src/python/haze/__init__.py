"""haze: a renderer for participating media by photon density estimation.

Load a Mitsuba scene, render it to a numpy array, compare images:

    import haze
    scene = haze.load("scenes/smoky-cornell.xml", defines={"spp": 8})
    image = scene.render(integrator="photonmapper",
                         params={"volumeEstimate": "beam", "causticPhotons": 0})
    haze.write_image("out.exr", image)          # float32 array (height, width, 3)
    print(haze.diff(image, "reference.exr")["relMSE"])

Functions: load, load_string, read_image, write_image, diff; and Mitsuba 3's script API
(set_variant, load_file, render, util.write_bitmap, Bitmap), so that `import haze as mi`
runs a Mitsuba 3 script.
Classes: Scene (render, info, integrator_parameters, set_medium); Error, SceneError,
ImageError (bad input: the command line's one line "FILE:LINE: what is wrong");
SceneWarning (parameters haze does not read, and the like).

A render with the same scene, settings and seed is the same image as
`haze render --seed SEED`, bit for bit. docs/python.md has a tutorial.
"""


class Error(Exception):
    """Bad input to haze.

    str(error) is the line the command line prints, "FILE:LINE: what is wrong".
    Attributes: file (None when the error is not about a file), line (None when it is
    about the file as a whole), message (the text after "FILE:LINE: ").
    """

    def __init__(self, text, file=None, line=None, message=None):
        super().__init__(text)
        self.file = file
        self.line = line
        self.message = text if message is None else message


class SceneError(Error):
    """A scene that cannot be loaded, or a render that cannot run as asked."""


class ImageError(Error):
    """An image file that cannot be read or written."""


class SceneWarning(UserWarning):
    """What haze warns about while loading (e.g. a parameter no plugin reads)."""


from . import _haze  # noqa: E402

_haze._set_classes(SceneError, ImageError, SceneWarning)

from ._haze import Scene, diff, load, load_string, read_image, write_image  # noqa: E402

for _f in (Scene, diff, load, load_string, read_image, write_image):
    _f.__module__ = __name__  # help() and tracebacks say haze.load, not haze._haze.load
del _f

# Mitsuba 3's script API (`import haze as mi`): haze/mitsuba.py, docs/python.md.
from .mitsuba import Bitmap, load_file, render, set_variant, util, variant, variants  # noqa: E402

__all__ = ["Bitmap", "Error", "ImageError", "Scene", "SceneError", "SceneWarning", "diff",
           "load", "load_file", "load_string", "read_image", "render", "set_variant", "util",
           "variant", "variants", "write_image"]
