"""The service's errors: one base, a subclass per HTTP status, each carrying its own
``detail`` (a sentence naming the problem) and ``errors`` (where and what, item by item).

Plain exceptions, no web framework: the results store raises them, the HTTP layer
(``service.api.errors``) turns any of them into the one error body, and the command
line prints them. Every one survives ``pickle`` (a multiprocessing pool, a Ray task).
"""

from collections.abc import Sequence
from typing import Any, ClassVar

# Each item of ``errors``: {"loc": [part, ...], "msg": "...", "type": "..."}.
ErrorItem = dict[str, Any]


class ServiceError(Exception):
    """The root of the service's own errors; ``status_code`` is its HTTP status."""

    status_code: ClassVar[int] = 400

    def __init__(self, detail: str, errors: Sequence[ErrorItem] = ()) -> None:
        super().__init__(detail)
        self.detail = detail
        self.errors = list(errors)

    def __reduce__(self) -> tuple[Any, ...]:
        return type(self), (self.detail, self.errors)


class NotFound(ServiceError):
    status_code = 404


class Unauthorized(ServiceError):
    status_code = 401


class PayloadTooLarge(ServiceError):
    status_code = 413


class UnsupportedMediaType(ServiceError):
    status_code = 415


class Unprocessable(ServiceError):
    """A request that parses but cannot be acted on (a body that is not a sweep, say)."""

    status_code = 422


class Unavailable(ServiceError):
    """The database cannot be reached or is busy: nothing was changed, try again."""

    status_code = 503


class SpecError(Unprocessable):
    """A spec that cannot run; ``field`` names the offending part (e.g. ``grid.lambda_w``).

    ``relation``: the parts are each valid alone but not together (``curve_points`` over
    ``steps``, too many trials, a parameter in both ``params`` and ``grid``) -- what the
    OpenAPI document's schema of single values cannot say.
    """

    def __init__(self, field: str, message: str, relation: bool = False) -> None:
        kind = "spec.relation" if relation else "spec.value"
        super().__init__(f"{field}: {message}", [{"loc": field.split("."), "msg": message, "type": kind}])
        self.field = field
        self.message = message
        self.relation = relation

    def __reduce__(self) -> tuple[Any, ...]:
        return type(self), (self.field, self.message, self.relation)


STATUS_ERRORS: dict[int, str] = {
    400: "the request is malformed",
    401: "this service needs an API token: send 'Authorization: Bearer <token>'",
    404: "no such resource",
    405: "the method is not allowed on this path (the Allow header lists those that are)",
    413: "the request body is larger than the service accepts",
    415: "the request body must be JSON (Content-Type: application/json)",
    422: "the request is well formed but invalid: detail and errors name the problem",
    500: "an internal error (a bug): nothing was changed",
    503: "the database is unreachable or busy: nothing was changed, try again",
}
"""What each status this service answers means, as the OpenAPI document says it."""
