"""The built-in OpenCV detector (no learned weights): cups by colour, people by background.

See :mod:`perception.detect.builtin` and ``docs/perception.md``.
"""

from perception.detect.background import BackgroundModel, BackgroundParams
from perception.detect.builtin import BuiltinDetector, BuiltinParams, FrameResult
from perception.detect.colour import COLOURS, ColourParams
from perception.detect.material import MATERIALS, MaterialModel

__all__ = [
    "COLOURS",
    "MATERIALS",
    "BackgroundModel",
    "BackgroundParams",
    "BuiltinDetector",
    "BuiltinParams",
    "ColourParams",
    "FrameResult",
    "MaterialModel",
]


def __dir__() -> list[str]:
    return list(__all__)
