"""The errors of ``core``: a bad parameter, named."""


class ParameterError(ValueError):
    """A parameter is unknown, does not apply, or has a value out of range.

    ``relation``: the values are each allowed alone but not together (``low_x`` not
    below ``high_x``, a tile coding too large): a schema of single values cannot say it.
    """

    def __init__(self, name: str, message: str, relation: bool = False) -> None:
        super().__init__(f"{name}: {message}")
        self.name = name
        self.message = message
        self.relation = relation

    def __reduce__(self) -> tuple[type["ParameterError"], tuple[str, str, bool]]:
        # the default pickles ``args`` (one string) and would call __init__ with it alone
        return type(self), (self.name, self.message, self.relation)
