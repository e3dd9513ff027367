"""JupyterLab as its users run it: the server, the browser, and what a test does in it.

Shared by the tests in this folder (``conftest.py``, ``test_lab.py``) and by
``tools/bench_lab.py``, under this module's own name.

:func:`serve` starts the project's JupyterLab (``.venv``'s ``jupyter lab``) on
127.0.0.1 at a free port with a random token, on a temporary copy of
``book/`` (JupyterLab writes checkpoints and may save notebooks: never into
the repository), with its settings, workspaces, runtime and data folders in
the same temporary place, so nothing of the user's home is read or written.
It stops the server's whole process group (the server and its kernels) when
the ``with`` block ends, whatever happened inside it.

In the browser (Debian's chromium, headless), ``window.jupyterapp`` is the
running JupyterLab (``--LabApp.expose_app_in_browser``): the tests open each
chapter with ``docmanager:open``, run it with ``notebook:run-all-cells`` and
read the notebook's model (its outputs) and its rendered cells.
"""

from __future__ import annotations

import contextlib
import json
import os
import pathlib
import secrets
import shutil
import socket
import subprocess
import sys
import tempfile
import time
import urllib.request

ROOT = pathlib.Path(__file__).resolve().parents[2]
BOOK = ROOT / "book"
CHAPTERS = sorted(p.name for p in BOOK.glob("exercise*.ipynb"))
CHROMIUM = os.environ.get("ROBOTICS1_CHROMIUM") or shutil.which("chromium") or "/usr/bin/chromium"
CHROMIUM_ARGS = [
    "--no-sandbox", "--disable-gpu", "--disable-quic", "--no-first-run",
    "--disable-background-networking", "--disable-component-update", "--disable-sync",
    # every chapter is open in its own tab and kernel at once: a tab in the
    # background must run at full speed
    "--disable-background-timer-throttling", "--disable-renderer-backgrounding",
    "--disable-backgrounding-occluded-windows",
]
START_TIMEOUT_S = 60.0    # the server answering /api/status
RUN_TIMEOUT_MS = 180_000  # one chapter's run-all (about 5-10 s here, alone)
TIMEOUT_MS = 30_000       # anything else in the page

# JupyterLab's settings for the test: every cell rendered (no windowing, so the
# whole notebook is in the page and can be read), no news fetched, no
# autosave (the copy is thrown away anyway), no 'kernel busy' favicon timers.
SETTINGS = {
    "@jupyterlab/notebook-extension/tracker.jupyterlab-settings": {"windowingMode": "none"},
    "@jupyterlab/docmanager-extension/plugin.jupyterlab-settings": {"autosave": False},
    "@jupyterlab/apputils-extension/notification.jupyterlab-settings": {
        "fetchNews": "false", "checkForUpdates": False},
}


def free_port() -> int:
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


class Lab:
    """A running JupyterLab: its ``url`` (with the token), ``root`` (the copy
    of book/ it serves) and ``log`` (its stdout and stderr so far)."""

    def __init__(self, proc, port, token, root, log_path):
        self.proc, self.port, self.token, self.root, self.log_path = proc, port, token, root, log_path
        self.base = f"http://127.0.0.1:{port}"
        self.url = f"{self.base}/lab?token={token}"

    @property
    def log(self) -> str:
        return self.log_path.read_text(errors="replace")

    def api(self, path: str):
        req = urllib.request.Request(f"{self.base}{path}", headers={"Authorization": f"token {self.token}"})
        with urllib.request.urlopen(req, timeout=5) as resp:
            return json.loads(resp.read())


@contextlib.contextmanager
def serve(book: pathlib.Path = BOOK, python: str | None = None):
    """Start JupyterLab on a temporary copy of ``book``; yield a :class:`Lab`.

    ``python`` is the interpreter whose ``jupyter lab`` runs (default: the
    project's ``.venv``, else this one).
    """
    if python is None:
        venv_python = ROOT / ".venv" / "bin" / "python"
        python = str(venv_python) if venv_python.exists() else sys.executable
    with tempfile.TemporaryDirectory(prefix="robotics1-lab-") as tmp:
        tmp = pathlib.Path(tmp)
        root = tmp / "book"
        shutil.copytree(book, root, ignore=shutil.ignore_patterns(".ipynb_checkpoints", "_build"))
        settings = tmp / "settings"
        for name, value in SETTINGS.items():
            (settings / name).parent.mkdir(parents=True, exist_ok=True)
            (settings / name).write_text(json.dumps(value))
        env = dict(os.environ)
        env.update({
            "JUPYTERLAB_SETTINGS_DIR": str(settings),
            "JUPYTERLAB_WORKSPACES_DIR": str(tmp / "workspaces"),
            "JUPYTER_RUNTIME_DIR": str(tmp / "runtime"),
            "JUPYTER_DATA_DIR": str(tmp / "data"),       # no user kernelspecs: the venv's python3
            "JUPYTER_CONFIG_DIR": str(tmp / "config"),   # no user config
            "IPYTHONDIR": str(tmp / "ipython"),
            "MPLBACKEND": "module://matplotlib_inline.backend_inline",
            "PYTHONHASHSEED": "0",
        })
        port, token = free_port(), secrets.token_hex(16)
        log_path = tmp / "lab.log"
        cmd = [python, "-m", "jupyterlab", "--no-browser", "--ServerApp.ip=127.0.0.1",
               f"--ServerApp.port={port}", "--ServerApp.port_retries=0",
               f"--IdentityProvider.token={token}", f"--ServerApp.root_dir={root}",
               "--LabApp.expose_app_in_browser=True", "--LabApp.news_url=None",
               "--LabApp.check_for_updates_class=jupyterlab.NeverCheckForUpdate",
               "--LabApp.extension_manager=readonly",
               "--ServerApp.open_browser=False", "--ServerApp.terminals_enabled=False"]
        if os.geteuid() == 0:   # CI and these machines run as root
            cmd.append("--allow-root")
        with open(log_path, "wb") as log:
            proc = subprocess.Popen(cmd, cwd=root, env=env, stdout=log, stderr=subprocess.STDOUT,
                                    stdin=subprocess.DEVNULL, start_new_session=True)
        lab = Lab(proc, port, token, root, log_path)
        try:
            deadline = time.monotonic() + START_TIMEOUT_S
            while True:
                if proc.poll() is not None:
                    raise RuntimeError(f"Expected JupyterLab to start, it exited with {proc.returncode}:\n{lab.log}")
                try:
                    lab.api("/api/status")
                    break
                except OSError:
                    if time.monotonic() > deadline:
                        raise RuntimeError(f"Expected JupyterLab on port {port} within {START_TIMEOUT_S} s, "
                                           f"got no answer:\n{lab.log}")
                    time.sleep(0.1)
            yield lab
        finally:
            stop(proc)


def stop(proc: subprocess.Popen, grace_s: float = 5.0) -> None:
    """End the server and every process it started.

    Kernels run in sessions of their own (jupyter_client starts them so), not
    in the server's process group: the whole family is listed first (psutil),
    then every member is sent SIGTERM at once (a kernel exits on it at once;
    the server's own polite shutdown would ask each kernel in turn), and
    whatever is still alive after ``grace_s`` is killed. Raises if anything
    survives that.
    """
    import psutil

    try:
        root = psutil.Process(proc.pid)
        family = [root, *root.children(recursive=True)]
    except psutil.NoSuchProcess:
        family = []
    for p in family:
        with contextlib.suppress(psutil.NoSuchProcess):
            p.terminate()
    _, alive = psutil.wait_procs(family, timeout=grace_s)
    for p in alive:
        with contextlib.suppress(psutil.NoSuchProcess):
            p.kill()
    _, alive = psutil.wait_procs(alive, timeout=grace_s)
    with contextlib.suppress(subprocess.TimeoutExpired):
        proc.wait(grace_s)
    if alive:
        raise RuntimeError(f"Expected JupyterLab and its kernels to stop, still running: {alive}")


# ----------------------------------------------------------------- the page
def allow_only(page, lab: Lab) -> list[str]:
    """Let the page reach this JupyterLab only; return the list that every
    other URL it tries is appended to (the request is aborted)."""
    blocked: list[str] = []
    local = (lab.base + "/", "data:", "blob:", "about:")

    def route(route):
        url = route.request.url
        if url.startswith(local):
            route.continue_()
        else:
            blocked.append(url)
            route.abort("internetdisconnected")

    page.route("**/*", route)
    return blocked


def open_lab(page, lab: Lab) -> None:
    """Load JupyterLab in ``page`` and wait until it is restored."""
    page.goto(lab.url, wait_until="domcontentloaded")
    page.wait_for_function("() => window.jupyterapp !== undefined", timeout=TIMEOUT_MS * 2)
    page.evaluate("async () => { await window.jupyterapp.started; await window.jupyterapp.restored; }")


# Open every notebook (each gets its own kernel), then run all cells of all of
# them at once, as a user clicking "Run All" in each tab would; the kernels run
# in parallel. Returns {path: {ok, seconds}}; ok is run-all's own verdict
# (false when a cell raised and the run stopped there).
RUN_ALL_JS = """
async (paths) => {
  const app = window.jupyterapp;
  const r1 = window.__r1 = window.__r1 || {panels: {}};
  const panels = [];
  for (const path of paths) {
    const panel = await app.commands.execute('docmanager:open', {path, factory: 'Notebook'});
    r1.panels[path] = panel;
    panels.push(panel);
  }
  await Promise.all(panels.map(async p => { await p.context.ready; await p.sessionContext.ready; }));
  const runs = panels.map(async (panel, k) => {
    const t0 = performance.now();
    const ok = await app.commands.execute('notebook:run-all-cells', {widgetId: panel.id, activate: false});
    return [paths[k], {ok: ok === true, seconds: (performance.now() - t0) / 1000}];
  });
  return Object.fromEntries(await Promise.all(runs));
}
"""

# What a reader sees in one notebook after the run: errors, images, rendered
# Markdown and math, widgets. The panel is brought to the front first, so
# that what is measured is what shows.
REPORT_JS = """
async ({path, timeoutMs}) => {
  const app = window.jupyterapp;
  const panel = window.__r1.panels[path];
  app.shell.activateById(panel.id);
  const kernel = panel.sessionContext.session.kernel;
  const deadline = performance.now() + timeoutMs;
  const frame = () => new Promise(r => requestAnimationFrame(() => r()));
  while (kernel.status !== 'idle' && performance.now() < deadline) { await frame(); }
  const cells = panel.content.widgets;
  const widgetMime = 'application/vnd.jupyter.widget-view+json';
  // widget views are made asynchronously: wait until each has its DOM
  const widgetCells = cells.map((c, i) => [c, i]).filter(([c]) => c.model.type === 'code'
      && c.model.outputs.toJSON().some(o => o.data && o.data[widgetMime]));
  while (performance.now() < deadline
         && widgetCells.some(([c]) => !c.node.querySelector('.jupyter-widgets'))) { await frame(); }
  const images = [...panel.content.node.querySelectorAll('.jp-OutputArea img')];
  await Promise.all(images.map(img => Promise.race([
      img.decode().catch(() => null), new Promise(r => setTimeout(r, Math.max(0, deadline - performance.now())))])));
  await frame();
  const text = node => {
    const copy = node.cloneNode(true);
    // the MathML / TeX that KaTeX and MathJax keep for screen readers is not shown
    // nor is the hidden editor of a rendered Markdown cell (its source)
    copy.querySelectorAll('.katex-mathml, mjx-assistive-mml, annotation, script, style, '
                          + '.jp-InputArea-editor, .jp-InputPrompt').forEach(n => n.remove());
    return copy.textContent;
  };
  const report = {kernel: kernel.status, errors: [], stderr: [], images: [], pngOutputs: [],
                  markdown: [], latex: [], widgets: []};
  cells.forEach((cell, i) => {
    const source = cell.model.sharedModel.getSource();
    if (cell.model.type === 'markdown') {
      report.markdown.push({cell: i, rendered: cell.rendered, math: /\\$/.test(source),
        typeset: cell.node.querySelectorAll('.katex, mjx-container').length,
        text: cell.rendered ? text(cell.node.querySelector('.jp-Cell-inputWrapper')) : ''});
      return;
    }
    if (cell.model.type !== 'code') return;
    const outputs = cell.model.outputs.toJSON();
    outputs.forEach(o => {
      if (o.output_type === 'error') report.errors.push({cell: i, ename: o.ename, evalue: o.evalue});
      if (o.output_type === 'stream' && o.name === 'stderr') report.stderr.push({cell: i, text: String(o.text)});
      if (o.data && o.data['image/png']) report.pngOutputs.push(i);
    });
    cell.node.querySelectorAll('[data-mime-type="application/vnd.jupyter.stderr"]').forEach(n =>
        report.stderr.push({cell: i, text: n.textContent.slice(0, 500)}));
    cell.node.querySelectorAll('.jp-OutputArea img').forEach(img => report.images.push({
        cell: i, loaded: img.complete && img.naturalWidth > 0, width: img.naturalWidth,
        shown: img.getBoundingClientRect().width, src: img.src.slice(0, 40)}));
    cell.node.querySelectorAll('.jp-OutputArea-output[data-mime-type="text/latex"]').forEach(n =>
        report.latex.push({cell: i, typeset: n.querySelectorAll('mjx-container, .katex').length,
                           text: text(n).slice(0, 200)}));
    cell.node.querySelectorAll('.jp-OutputArea-output[data-mime-type="text/markdown"]').forEach(n =>
        report.markdown.push({cell: i, rendered: true, math: false, typeset: 0, text: text(n)}));
    if (outputs.some(o => o.data && o.data[widgetMime])) {
      const sliders = [...cell.node.querySelectorAll('.widget-slider')];
      report.widgets.push({cell: i, sliders: sliders.length,
        shown: sliders.filter(s => s.getBoundingClientRect().width > 0
                                   && s.querySelector('.noUi-handle')).length,
        images: cell.node.querySelectorAll('.widget-image').length,
        outputs: cell.node.querySelectorAll('.widget-output').length});
    }
  });
  return report;
}
"""

# Arm the measurement of one slider move in a widget cell: focus the handle of
# its first slider (scrolled into view), remember what the widget shows, and
# start waiting for the redraw. The clock starts at the keydown (a capture
# listener on the document) and stops when the kernel has gone idle after the
# change, every image of the widget shows a new picture (decoded) and, for a
# widget without images, its printed text changed; then one more frame is
# painted. Python presses the key and awaits window.__r1.move.
ARM_MOVE_JS = """
({path, cell, timeoutMs}) => {
  const app = window.jupyterapp;
  const panel = window.__r1.panels[path];
  if (app.shell.currentWidget !== panel) app.shell.activateById(panel.id);
  const kernel = panel.sessionContext.session.kernel;
  const node = panel.content.widgets[cell].node;
  const slider = node.querySelector('.widget-slider');
  const handle = slider && slider.querySelector('.noUi-handle');
  if (!handle) throw new Error('no slider handle in cell ' + cell);
  const readout = () => (slider.querySelector('.widget-readout') || {}).textContent;
  handle.scrollIntoView({block: 'center'});
  handle.focus();
  const images = () => [...node.querySelectorAll('.widget-image')];
  const printed = () => [...node.querySelectorAll('.widget-output')].map(n => n.textContent).join('\\n');
  const before = {src: images().map(i => i.src), text: printed()};
  let t0 = null, idle = false;
  const onKey = () => { if (t0 === null) t0 = performance.now(); };
  document.addEventListener('keydown', onKey, true);
  const onMsg = (_, msg) => {
    if (t0 !== null && msg.header.msg_type === 'status' && msg.content.execution_state === 'idle') idle = true;
  };
  kernel.iopubMessage.connect(onMsg);
  const frame = () => new Promise(r => requestAnimationFrame(() => r()));
  window.__r1.move = (async () => {
    const start = performance.now();
    try {
      while (performance.now() - start < timeoutMs) {
        const imgs = images();
        const redrawn = imgs.length
          ? imgs.every((img, k) => img.src !== before.src[k])
          : printed() !== before.text;
        if (t0 !== null && idle && redrawn) {
          await Promise.all(imgs.map(img => img.decode().catch(() => null)));
          await frame();
          const ms = performance.now() - t0;
          return {ms, redrawn: true, text: printed().slice(0, 300), value: readout()};
        }
        await frame();
      }
      return {ms: null, redrawn: false, keydown: t0 !== null, idle, text: printed().slice(0, 300)};
    } finally {
      document.removeEventListener('keydown', onKey, true);
      kernel.iopubMessage.disconnect(onMsg);
    }
  })();
  return readout();
}
"""


def move_slider(page, path: str, cell: int, key: str, timeout_ms: int = 10_000) -> dict:
    """Press ``key`` on the first slider of the widget in ``cell``; return the
    redraw's measurement (``ms``, ``redrawn``, the printed ``text``)."""
    page.evaluate(ARM_MOVE_JS, {"path": path, "cell": cell, "timeoutMs": timeout_ms})
    page.keyboard.press(key)
    return page.evaluate("() => window.__r1.move")


def measure_widget(page, path: str, cell: int, moves: int = 10) -> list[dict]:
    """``moves`` slider moves, right and left in turn; one measurement each."""
    return [move_slider(page, path, cell, "ArrowRight" if k % 2 == 0 else "ArrowLeft")
            for k in range(moves)]


# ----------------------------------------------------------------- results
def medians(redraws: dict[str, list[float]]) -> dict[str, float]:
    import statistics

    return {name: statistics.median(ms) for name, ms in redraws.items() if ms}


def summary(redraws: dict[str, list[float]], times: dict[str, float]) -> list[str]:
    lines = [f"{name:<22} {m:7.1f} ms  (median of {len(redraws[name])}, "
             f"min {min(redraws[name]):.0f}, max {max(redraws[name]):.0f})"
             for name, m in medians(redraws).items()]
    lines += [f"{name:<22} {value:7.1f}" for name, value in times.items()]
    return lines


def write_bench(redraws: dict[str, list[float]], times: dict[str, float]) -> None:
    """Write the medians to ``$ROBOTICS1_LAB_BENCH`` (flat {"label [unit]": number}), if set."""
    target = os.environ.get("ROBOTICS1_LAB_BENCH")
    if not target or not redraws:
        return
    data = {f"lab redraw {name} [ms]": round(m, 1) for name, m in medians(redraws).items()}
    data.update({f"lab {name}": round(v, 2) for name, v in times.items()})
    path = pathlib.Path(target)
    path.parent.mkdir(parents=True, exist_ok=True)
    path.write_text(json.dumps(data, indent=1) + "\n")
