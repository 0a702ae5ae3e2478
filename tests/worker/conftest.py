import pytest
import ray

from worker.dispatcher import start_ray


@pytest.fixture(scope="session")
def local_ray():
    """A real local Ray for this test session (two CPUs, as the machine has)."""
    start_ray(None, num_cpus=2)
    yield
    ray.shutdown()
