"""Exceptions raised for bad input: one clear sentence each, never a traceback at the CLI."""


class FourbarError(ValueError):
    """Bad input to fourbar: invalid lengths, an impossible pose, an unknown mode."""


class OutOfRangeError(FourbarError):
    """A driving angle outside the joint's range of motion (the chain cannot close there)."""


class SingularPoseError(FourbarError):
    """A pose at which the requested quantity does not exist (e.g. driving a dead-centre joint)."""
