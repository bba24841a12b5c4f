"""The package's exceptions: each carries the words of whoever refused (the coordinator, the
RIB port, a key file) or of the request that was called wrongly."""


class RibFarmError(Exception):
    """A request the coordinator refused or could not be asked, in its words."""


class Unreachable(RibFarmError):
    """The coordinator gave no reply: nothing listens, keys refused, or no answer in time."""


class RiError(RibFarmError):
    """A RenderMan Interface call with arguments its request cannot take."""
