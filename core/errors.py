"""The root error of ``core``: a bad parameter, named."""


class ParameterError(ValueError):
    """A parameter is unknown, does not apply, or has a value out of range."""

    def __init__(self, name: str, message: str) -> None:
        super().__init__(f"{name}: {message}")
        self.name = name
        self.message = message
