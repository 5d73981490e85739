"""The errors of motion_library (no imports: the CLI sorts errors with it at start-up)."""


class MotionLibraryError(ValueError):
    """A clip, a library folder or a motion file that cannot be used; the message names it."""


class ClipError(MotionLibraryError):
    """A clip that cannot be used; the message names the file, the field and the problem."""


class BvhError(MotionLibraryError):
    """A BVH file, or its mapping file, that cannot be retargeted; the message names the file and why."""
