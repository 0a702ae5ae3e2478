"""Every exception class of core, service and worker survives pickle (a multiprocessing pool,
a Ray task), so a bad parameter in a worker process reaches its caller as itself."""

import importlib
import inspect
import multiprocessing
import pickle
import pkgutil

import pytest

import core
import service
import worker

SAMPLE = {str: "alpha_w", int: 422, bool: True, float: 0.5}


def exception_classes() -> list[type[BaseException]]:
    found = set()
    for package in (core, service, worker):
        for info in pkgutil.walk_packages(package.__path__, package.__name__ + "."):
            module = importlib.import_module(info.name)
            for _, cls in inspect.getmembers(module, inspect.isclass):
                if issubclass(cls, BaseException) and cls.__module__.split(".")[0] in ("core", "service", "worker"):
                    found.add(cls)
    return sorted(found, key=lambda c: f"{c.__module__}.{c.__qualname__}")


def example(cls: type[BaseException]) -> BaseException:
    """An instance made with a value of its annotated type for every argument."""
    hints = inspect.get_annotations(cls.__init__, eval_str=True)
    args = []
    for name, p in inspect.signature(cls.__init__).parameters.items():
        if name == "self" or p.kind in (p.VAR_POSITIONAL, p.VAR_KEYWORD):
            continue
        hint = hints.get(name, str)
        args.append(SAMPLE.get(hint, []) if p.default is p.empty else
                    (not p.default if isinstance(p.default, bool) else p.default))
    return cls(*args)


CLASSES = exception_classes()


def test_the_walk_finds_the_errors():
    names = {c.__name__ for c in CLASSES}
    assert {"ParameterError", "ServiceError", "SpecError", "NotFound", "Unavailable", "ApiError"} <= names


@pytest.mark.parametrize("cls", CLASSES, ids=lambda c: f"{c.__module__}.{c.__name__}")
def test_every_error_survives_pickle(cls):
    error = example(cls)
    again = pickle.loads(pickle.dumps(error))
    assert type(again) is cls and str(again) == str(error) and vars(again) == vars(error)


def test_a_bad_parameter_in_a_pool_raises_there_instead_of_hanging():
    with multiprocessing.get_context("spawn").Pool(1) as pool:
        pending = pool.apply_async(core.run_trial, ("cartpole", "ac", {"alpha_w": -1.0}, 10, 0))
        with pytest.raises(core.ParameterError) as raised:
            pending.get(timeout=120)
    assert raised.value.name == "alpha_w" and "positive" in raised.value.message
