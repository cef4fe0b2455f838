"""The ASGI app: the JSON API under ``/api``, the page at ``/``, OpenAPI at ``/docs``."""

from __future__ import annotations

import logging
from importlib import resources
from pathlib import Path

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import FileResponse, JSONResponse
from fastapi.staticfiles import StaticFiles
from starlette.exceptions import HTTPException
from starlette.middleware.trustedhost import TrustedHostMiddleware

from cemrs_console.api import repair, sandbox, sessions, study
from cemrs_console.config import ConsoleConfig
from cemrs_console.errors import ConsoleError, one_line
from cemrs_console.services import Console
from cemrs_core.app import Plugins
from cemrs_core.plugin import CemrsError

log = logging.getLogger("cemrs")

STATIC = Path(str(resources.files("cemrs_console") / "static"))

DESCRIPTION = """The JSON API of the cemrs operator console (`cemrs serve`).

A session holds one scenario's D as repaired so far, its system solution S and every foil
asked. `GET /api/sessions/{sid}/plan` and `POST /api/sessions/{sid}/foils` answer with
exactly the JSON of `cemrs plan --format json` and `cemrs explain --format json`
(docs/reference/json.md); the other routes answer with a session's state. Every error is
`{"detail": "one line"}` with status 400, 404, 409 or 422.
"""


def create_app(config: ConsoleConfig, plugins: Plugins | None = None, warm: bool = False) -> FastAPI:
    """The console for ``config``; ``plugins`` default to what is installed."""
    shared = Console(config, plugins)
    if warm:
        shared.warm()
    app = FastAPI(title="cemrs console", version="0.1.0", description=DESCRIPTION)
    app.state.console = shared
    if config.allowed_hosts != ("*",):  # a page of another site must not reach a loopback server by DNS tricks
        app.add_middleware(TrustedHostMiddleware, allowed_hosts=list(config.allowed_hosts))
    _handlers(app)
    for module in (sessions, sandbox, repair, study):
        app.include_router(module.router)
    app.mount("/static", StaticFiles(directory=STATIC), name="static")

    @app.get("/", include_in_schema=False)
    def index() -> FileResponse:
        return FileResponse(STATIC / "index.html", headers={"Cache-Control": "no-cache"})

    return app


def _handlers(app: FastAPI) -> None:
    @app.exception_handler(ConsoleError)
    def console_error(request: Request, exc: ConsoleError) -> JSONResponse:
        return JSONResponse({"detail": str(exc), **exc.extra}, status_code=exc.status)

    @app.exception_handler(CemrsError)
    def cemrs_error(request: Request, exc: CemrsError) -> JSONResponse:
        return JSONResponse({"detail": one_line(exc)}, status_code=400)

    @app.exception_handler(RequestValidationError)
    def invalid(request: Request, exc: RequestValidationError) -> JSONResponse:
        return JSONResponse({"detail": _validation_line(exc)}, status_code=422)

    @app.exception_handler(HTTPException)
    def http_error(request: Request, exc: HTTPException) -> JSONResponse:
        return JSONResponse({"detail": str(exc.detail)}, status_code=exc.status_code, headers=exc.headers)

    @app.exception_handler(Exception)
    def internal(request: Request, exc: Exception) -> JSONResponse:
        # a bug of ours or a plugin's: one line to the page, the traceback to the server's log
        log.exception("internal error on %s %s", request.method, request.url.path)
        return JSONResponse({"detail": f"internal error ({type(exc).__name__}): {one_line(exc)}"}, status_code=500)


def _validation_line(exc: RequestValidationError) -> str:
    """Each problem of a body or parameter as 'field: what is wrong' (the first three), on one line."""
    errors = exc.errors()
    if not errors:
        return "the request is not of the documented shape"
    parts = []
    for err in errors[:3]:
        if err.get("type") == "json_invalid":
            reason = (err.get("ctx") or {}).get("error")
            return f"the body is not valid JSON{': ' + str(reason) if reason else ''}"
        loc = [str(p) for p in err.get("loc", ()) if p not in ("body", "query", "path")]
        msg = "unknown field" if err.get("type") == "extra_forbidden" else str(err.get("msg", "invalid"))
        parts.append(f"{'.'.join(loc) + ': ' if loc else ''}{msg}")
    more = f" (and {len(errors) - 3} more)" if len(errors) > 3 else ""
    return "; ".join(parts) + more
