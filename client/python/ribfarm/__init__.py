"""ribfarm from Python: Client (jobs on a coordinator, over its own protocol) and ri (the
RenderMan Interface, writing RIB to a file or streaming it to a coordinator's RIB port).

Client needs pyzmq and protobuf; ri needs neither, so it also runs where they are missing
(a Blender without them writes RIB files)."""
from ribfarm.errors import RibFarmError, RiError, Unreachable

__all__ = ["Client", "RibFarmError", "RiError", "Unreachable", "ri"]


def __getattr__(name):
    if name == "Client":
        from ribfarm.client import Client
        return Client
    raise AttributeError(f"module 'ribfarm' has no attribute {name!r}")
