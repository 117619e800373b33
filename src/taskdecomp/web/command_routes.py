"""The command's routes: its reading as the user types, then its plan and verify's verdicts
streamed as server-sent events from a worker process.

Holds:
    router -- ``POST /api/s/{session}/read`` (the reading, or the parser's message and its
        near-miss suggestions), ``POST /api/s/{session}/plan`` (a ticket for the command),
        ``GET /api/s/{session}/plan/{ticket}`` (the events of :mod:`plan_worker`).
"""

from __future__ import annotations

import asyncio
import json
import sys
import uuid
from collections import OrderedDict
from typing import Any

from fastapi import APIRouter, Body, Request
from fastapi.responses import JSONResponse
from sse_starlette.sse import EventSourceResponse

from taskdecomp.errors import TaskdecompError
from taskdecomp.task import CommandError, parse_command
from taskdecomp.web.scene_text import ModelError, check_model, page_message

__all__ = ["router"]

router = APIRouter()
#: tickets of commands to plan: (session, scene text, command), the last few kept
_tickets: OrderedDict[str, tuple[str, str, str]] = OrderedDict()
MAX_COMMAND = 500


def _checked(request: Request, session: str, body: Any):
    request.app.state.workspace.session(session)
    if not isinstance(body, dict) or not isinstance(body.get("command"), str):
        raise ModelError("give {model, command}")
    command = body["command"].strip()
    if not command or len(command) > MAX_COMMAND:
        raise ModelError(f"a command is 1 to {MAX_COMMAND} characters")
    text, scene, error = check_model(body.get("model"))
    return command, text, scene, error


def _refusal(message: str, suggestions: dict | None = None, where: str = "command") -> dict:
    return {
        "ok": False,
        "where": where,
        "message": page_message(message),
        "suggestions": suggestions or {},
    }


@router.post("/api/s/{session}/read")
def read(request: Request, session: str, body: Any = Body(...)):  # noqa: B008
    """What the command means in the page's scene ("understood: ..."), or why not."""
    try:
        command, _, scene, error = _checked(request, session, body)
    except ModelError as bad:
        return JSONResponse({"detail": str(bad)}, status_code=422)
    if scene is None:
        return _refusal(f"the scene is not valid yet: {error['message']}", where="scene")
    try:
        reading = parse_command(scene, command)
    except CommandError as refused:
        return _refusal(str(refused), refused.suggestions)
    except TaskdecompError as refused:
        return _refusal(str(refused))
    return {"ok": True, **reading.to_dict()}


@router.post("/api/s/{session}/plan")
def plan(request: Request, session: str, body: Any = Body(...)):  # noqa: B008
    """A ticket to stream the plan of a command the parser reads."""
    answer = read(request, session, body)
    if not isinstance(answer, dict) or not answer.get("ok"):
        return answer
    command, text, _, _ = _checked(request, session, body)
    ticket = uuid.uuid4().hex
    _tickets[ticket] = (session, text, command)
    while len(_tickets) > 64:
        _tickets.popitem(last=False)
    return {"ok": True, "ticket": ticket, "understood": answer["understood"]}


@router.get("/api/s/{session}/plan/{ticket}")
async def plan_events(request: Request, session: str, ticket: str):
    """The plan, then verify's verdicts one by one, as they come from the worker."""
    kept = _tickets.get(ticket)
    if kept is None or kept[0] != session:
        return JSONResponse({"detail": "no such plan ticket"}, status_code=404)
    _, text, command = kept

    async def events():
        process = await asyncio.create_subprocess_exec(
            sys.executable, "-m", "taskdecomp.web.plan_worker",
            stdin=asyncio.subprocess.PIPE, stdout=asyncio.subprocess.PIPE,
            stderr=asyncio.subprocess.PIPE,
        )  # fmt: skip
        assert process.stdin is not None and process.stdout is not None
        process.stdin.write(json.dumps({"text": text, "command": command}).encode())
        process.stdin.close()
        yield {"event": "started", "data": json.dumps({"command": command})}
        try:
            while True:
                line = await process.stdout.readline()
                if not line:
                    break
                data = json.loads(line)
                if isinstance(data.get("message"), str):
                    data["message"] = page_message(data["message"])
                yield {"event": data.pop("event"), "data": json.dumps(data)}
            code = await process.wait()
            if code not in (0, 2):
                assert process.stderr is not None
                tail = (await process.stderr.read()).decode("utf-8", "replace").strip()
                last = tail.splitlines()[-1] if tail else f"exit status {code}"
                yield {"event": "error", "data": json.dumps({"message": f"the planner "
                       f"failed: {last}"})}  # fmt: skip
            yield {"event": "end", "data": "{}"}
        finally:
            if process.returncode is None:  # the page went away: stop the work
                process.kill()
                await process.wait()

    return EventSourceResponse(events())
