"""The web page of ``taskdecomp serve``: draw the home, type the command, see the plan and
verify's verdicts, train, watch an episode (the ``web`` extra: FastAPI, uvicorn,
sse-starlette, python-multipart).

Modules: :mod:`~taskdecomp.web.app` (the app), :mod:`~taskdecomp.web.sessions` (each page's
folder), :mod:`~taskdecomp.web.scene_text` and :mod:`~taskdecomp.web.scene_routes` (the
home), :mod:`~taskdecomp.web.command_routes` and :mod:`~taskdecomp.web.plan_worker` (the
command), :mod:`~taskdecomp.web.jobs`, :mod:`~taskdecomp.web.run_routes` and
:mod:`~taskdecomp.web.episode` (training and watching); the page is ``static/``.
"""
