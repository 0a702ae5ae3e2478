"""The dashboard at ``/``: its page and files, served from the package (no CDN, no build step).

The files are public, as the page of any web application is; the data they show comes from
the API under its own token rule, which the page asks for when ``GET /health`` says it is
needed.  Only the files the package ships are served: the set is read once, so that no path
of a request reaches the file system.
"""

from fastapi import APIRouter
from fastapi.responses import FileResponse, Response

from service.dashboard import STATIC
from service.errors import NotFound

router = APIRouter(include_in_schema=False)

MEDIA_TYPES = {".html": "text/html; charset=utf-8", ".js": "text/javascript; charset=utf-8",
               ".mjs": "text/javascript; charset=utf-8", ".css": "text/css; charset=utf-8",
               ".txt": "text/plain; charset=utf-8", ".md": "text/plain; charset=utf-8",
               ".svg": "image/svg+xml"}
FILES = {p.relative_to(STATIC).as_posix(): p for p in STATIC.rglob("*")
         if p.is_file() and p.suffix in MEDIA_TYPES}
# scripts only from the service itself; styles inline too (the charting library sets them)
POLICY = ("default-src 'self'; script-src 'self'; style-src 'self' 'unsafe-inline'; img-src 'self' data: blob:; "
          "connect-src 'self'; object-src 'none'; base-uri 'none'; frame-ancestors 'none'")
HEADERS = {"Content-Security-Policy": POLICY, "X-Content-Type-Options": "nosniff",
           "Cache-Control": "no-cache"}


@router.get("/")
def page() -> Response:
    return FileResponse(FILES["index.html"], media_type=MEDIA_TYPES[".html"], headers=HEADERS)


@router.get("/dashboard/{path:path}")
def asset(path: str) -> Response:
    file = FILES.get(path)
    if file is None:
        raise NotFound(f"no dashboard file {path!r}")
    return FileResponse(file, media_type=MEDIA_TYPES[file.suffix], headers=HEADERS)
