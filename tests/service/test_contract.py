"""The OpenAPI document is true: schemathesis (pinned) fuzzes the ASGI app with every check,
every phase (examples, coverage, fuzzing, stateful), and the run has no failure.

One allowance, and it is checked rather than waved through: a request the schema admits may
be refused with 422 only for a rule between values that JSON Schema cannot say (``curve_points``
over ``steps``, too many trials, a parameter both fixed and swept, ``low_x`` not below
``high_x``; a profile's ``low`` above its ``high``); the service marks those errors
``spec.relation``, and any other 422 of a schema-valid request is a failure (``relations_only``).
"""

import schemathesis
from fastapi.testclient import TestClient
from schemathesis.config import SchemathesisConfig
from schemathesis.engine import Status, events, from_schema

from service.api.app import create_app
from service.settings import Settings

# schemathesis' own list, and 422: a 422 of a schema-valid request is judged by relations_only
WITH_RELATIONS = {"checks": {"positive_data_acceptance": {
    "expected-statuses": ["2xx", "3xx", "401", "403", "404", "409", "429", "5xx", "422"]}}}
RELATED = {("POST", "/sweeps"), ("GET", "/sweeps/{sweep_id}/profile")}
RUN = {
    "seed": 20261216,
    "checks": {"enabled": True},
    "generation": {"max-examples": 25},
    "phases": {"stateful": {"max-steps": 6}},
    "operations": [{"include-path-regex": "^/sweeps$", "include-method": "POST", **WITH_RELATIONS},
                   {"include-path-regex": "^/sweeps/{sweep_id}/profile$", "include-method": "GET",
                    **WITH_RELATIONS}],
}


@schemathesis.check
def relations_only(ctx, response, case):
    """A schema-valid request refused with 422 names only relations between values."""
    meta = case.meta
    if (case.operation.method.upper(), case.operation.path) not in RELATED or meta is None \
            or not meta.generation.mode.is_positive or response.status_code != 422:
        return None
    errors = response.json().get("errors") or [{"type": "none"}]
    kinds = {e.get("type") for e in errors}
    if kinds != {"spec.relation"}:
        raise AssertionError(f"a schema-valid request was refused for {kinds}: {response.json()['detail']}")
    return None


def describe(recorder, case_id: str) -> str:
    """The request and the answer of a failed case, enough to reproduce it by hand."""
    interaction = recorder.interactions.get(case_id)
    if interaction is None:
        return ""
    req, resp = interaction.request, interaction.response
    body = (req.body or b"")[:300] if isinstance(req.body, bytes) else str(req.body)[:300]
    answer = f"{resp.status_code} {(resp.content or b'')[:300]!r}" if resp is not None else "no answer"
    return f"{req.method} {req.uri} {body!r} -> {answer}"


def failures_of(app) -> list[str]:
    schema = schemathesis.openapi.from_asgi("/openapi.json", app, config=SchemathesisConfig.from_dict(RUN))
    found, phases = [], set()
    for event in from_schema(schema).execute():
        if isinstance(event, events.ScenarioFinished) and event.status != Status.SKIP:
            phases.add(event.phase.name)
            for case_id, checks in event.recorder.checks.items():
                for check in checks:
                    if check.status == Status.FAILURE:
                        title = check.failure_info.failure.title if check.failure_info else ""
                        found.append(f"[{event.phase.name}] {check.name}: {title}: "
                                     f"{describe(event.recorder, case_id)}")
            if event.status == Status.ERROR:
                found.append(f"{event.label} [{event.phase.name}]: error")
        elif isinstance(event, events.NonFatalError | events.FatalError):
            found.append(f"error: {getattr(event, 'info', event)}")
    assert {"EXAMPLES", "COVERAGE", "FUZZING", "STATEFUL_TESTING"} <= phases, phases
    return sorted(set(found))


def test_schemathesis_finds_no_failure(tmp_path):
    # a small trial limit, so that generated sweeps stay small; no dispatcher: nothing runs
    app = create_app(Settings(db=f"sqlite:///{tmp_path / 'contract.db'}", max_trials=2000))
    with TestClient(app):  # the lifespan: migrations and the store
        assert failures_of(app) == []
