"""The library's own error types: a user mistake becomes one of these, and the CLI prints it as one line."""


class RsmtError(Exception):
    """Base class for every error caused by input (files, arguments, checkpoints) rather than by a bug."""


class BvhError(RsmtError):
    """A BVH file that cannot be read: malformed hierarchy, bad motion values, truncated data."""


class DataError(RsmtError):
    """A dataset folder, cache or clip that does not have the layout or content the command needs."""


class SkeletonError(RsmtError):
    """A skeleton that does not fit the spec, dataset or checkpoint it is used with."""
