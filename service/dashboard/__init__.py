"""The dashboard's files: a page, its scripts and styles, and the vendored libraries they use
(``static/vendor``), all served by the service itself (``service.api.routes.dashboard``).

No Python runs here; the front end reads the same HTTP API every other client reads.
"""

from pathlib import Path

STATIC = Path(__file__).parent / "static"
