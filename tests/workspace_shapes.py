"""Hand-built workspace boundaries for tests (only their pieces matter for
contains, distance, polyline, resample and plot_boundary)."""

from robotics1.workspace import Segment, WorkspaceBoundary


def boundary(*pieces):
    """A WorkspaceBoundary of these pieces, in order."""
    return WorkspaceBoundary(tuple(pieces), (0.0, 0.0), (0.0, 0.0), 1.0, (0.0, 0.0), ())


def polygon(*vertices):
    """The closed polygon through ``vertices``, in order."""
    return boundary(*(Segment(a, b) for a, b in zip(vertices, vertices[1:] + vertices[:1])))
