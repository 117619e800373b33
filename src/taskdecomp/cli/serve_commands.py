"""The ``serve`` command: the web page (draw the home, type the command, see the plan, train,
watch), on 127.0.0.1 unless told otherwise."""

from __future__ import annotations

import argparse
import sys
import threading

from taskdecomp.cli.common import bounded_int, output_folder
from taskdecomp.errors import TaskdecompError

__all__ = ["add_commands"]

LOCAL = ("127.0.0.1", "localhost", "::1")


def _cmd_serve(args: argparse.Namespace) -> int:
    try:
        import uvicorn

        from taskdecomp.web.app import create_app
    except ImportError as error:
        raise TaskdecompError(
            f"serve needs the web extra ({error.name} is missing): pip install taskdecomp[web]"
        ) from None
    folder = output_folder(args.dir, "--dir")
    if args.host not in LOCAL:
        print(
            f"taskdecomp serve: warning: listening on {args.host}: anyone who can reach this "
            "address can use the page, train on this machine and write in "
            f"{folder}; the page has no login",
            file=sys.stderr,
        )
    url = f"http://{'127.0.0.1' if args.host in ('0.0.0.0', '::') else args.host}:{args.port}/"
    print(f"taskdecomp serve: {url} (the pages' work in {folder}; Ctrl-C stops)", flush=True)
    if not args.no_browser:
        import webbrowser  # here: it loads subprocess, which no other command's start needs

        threading.Timer(1.0, lambda: webbrowser.open(url)).start()
    uvicorn.run(create_app(folder), host=args.host, port=args.port, log_level="warning")
    return 0


def add_commands(commands) -> None:
    serve = commands.add_parser("serve", help="the web page: draw the home, plan, train, watch")
    serve.add_argument("--port", type=bounded_int(1, 65535), default=8765,
                       help="the port (default 8765)")  # fmt: skip
    serve.add_argument("--host", default="127.0.0.1",
                       help="the address to listen on (default 127.0.0.1, this machine only; "
                       "another one is warned about)")  # fmt: skip
    serve.add_argument("--dir", default="taskdecomp-web",
                       help="the folder of the pages' scenes, runs and reports (default "
                       "taskdecomp-web)")  # fmt: skip
    serve.add_argument("--no-browser", action="store_true", help="do not open a browser")
    serve.set_defaults(run=_cmd_serve)
