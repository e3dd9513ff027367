"""The exam on paper: an exam paper and its answer key as A4 PDFs (``robotics1 variant --pdf``).

For a seeded practice variant (``robotics1 variant --seed N --pdf``) or for
the exam itself (``robotics1 variant --exam --pdf``, the data of the
package's data file) this module writes two HTML pages and prints each to
PDF with Chromium through playwright, offline (only ``file:`` and ``data:``
requests; every other request is aborted, and one is an error):

* ``exam.pdf``, the paper: a header (the course, the date, or a blank date
  line for a practice variant, the duration and the rules of the exam, as
  in the exam's own header, :data:`EXAM`), then the five statements with
  their data and their statement figures, each from the exercise's
  specification (:attr:`robotics1.exam.spec.Exercise.texts`). Nothing of
  the answers: no answer box, no solution, no solution figure.
* ``answers.pdf``, the key to grade with: for each exercise its statement
  (the data), the class of each inverse problem (Exercise 1's YXY angles:
  regular or singular; Exercise 5: the class of each target), every answer
  exactly as ``robotics1 solve`` prints it (:func:`robotics1.exam.text.format_text`,
  4 decimals), the key steps (the specification's solution text and
  figures) and the independent checks the answers passed.

The formulas are typeset by a local copy of MathJax 3 (``tex-chtml.js``;
:func:`find_mathjax`: the ``ROBOTICS1_MATHJAX`` folder, or the repository's
``node_modules/mathjax`` that ``npm ci`` installs); Chromium is
``ROBOTICS1_CHROMIUM`` or Debian's ``chromium``. When one of them, or the
Python package playwright, is missing, :func:`require` raises
:class:`PaperError` naming it (the command prints that one line).

The figures are those of :func:`robotics1.variants.figures`, drawn again at
:data:`PAPER_DPI` for print. Before printing, a page whose content is wider
than the paper, a formula MathJax could not typeset or an image that did
not load stops the printing.

Examples
--------
>>> print(markdown_html("A list:\\n\\n- one\\n- two < three"))
<p>A list:</p>
<ul><li>one</li><li>two &lt; three</li></ul>
>>> numbers_in("P1 = (1.5000, -0.2500), N = 144000, x^2")
['1.5000', '-0.2500', '144000', '2']
"""

from __future__ import annotations

import html
import io
import os
import pathlib
import re
import shutil

__all__ = ["EXAM", "PAPER_DPI", "PaperError", "exam_variant", "markdown_html", "paper_html", "key_html",
           "printed_answers", "answer_numbers", "data_numbers", "leaked_numbers", "numbers_in", "find_mathjax", "find_chromium",
           "require", "offline_context", "print_pdf", "write_paper"]

#: The exam's own header (the first page and the last line of its text,
#: ``/work/shared/exam/midterm-2024-11-22.md``): course, test, date, duration, rules.
EXAM = {"course": "Robotics 1", "test": "Midterm test", "date": "22 November 2024",
        "duration": "180 minutes", "rules": "Open books."}

#: The figures' resolution on paper (the pages' figures use ``variants.FIG_DPI``).
PAPER_DPI = 150


class PaperError(RuntimeError):
    """What the paper cannot be printed without (Chromium, playwright, MathJax), or what would
    print wrong (content wider than the page, a formula left untypeset, an image missing)."""


# ------------------------------------------------------------------ the exam's own data
def exam_variant() -> dict:
    """The exam itself as a variant: the data of the package's data file
    (:meth:`robotics1.exam.spec.Exercise.exam_data`; Exercise 5 with its four targets), in the
    shape of :func:`robotics1.variants.draw` (``seed`` None, a ``title`` and a ``source``)."""
    from . import exam

    data = {ex: spec.exam_data() for ex, spec in exam.EXERCISES.items() if ex != "ex5"}
    targets = list(exam.load_data()["ex5"]["targets"])
    spread = [exam.exam_data("ex5", t) for t in targets]
    data["ex5"] = {"L": spread[0]["L"],
                   "targets": [{k: t[k] for k in ("p_x", "p_y", "p_z", "alpha")} for t in spread]}
    return {"seed": None, "data": data, "notes": {}, "title": f"The exam of {EXAM['date']}",
            "source": "the exam's own data (`./run variant --exam`)"}


# ------------------------------------------------------------------ numbers, as printed
_NUMBER = re.compile(r"(?<![\w.])-?\d+(?:\.\d+)?(?:e[+-]?\d+)?(?![\w])")


def numbers_in(text: str) -> list[str]:
    """The numbers of a text as written (a minus sign as ``-``), not those inside names such
    as ``P1`` or ``q3``."""
    return _NUMBER.findall(text.replace("\u2212", "-"))


def printed_answers(solutions: dict) -> dict:
    """Every exercise's answers as ``robotics1 solve`` prints them (4 decimals): exercise ->
    text (Exercise 5: one text per target)."""
    from . import exam

    out = {}
    for ex, sol in solutions.items():
        sols = sol if isinstance(sol, list) else [sol]
        out[ex] = [exam.format_text(ex, s.answers, 4) for s in sols]
        if not isinstance(sol, list):
            out[ex] = out[ex][0]
    return out


def answer_numbers(solutions: dict) -> set[str]:
    """The numbers of every answer at the decimals printed (:func:`printed_answers`), less the
    explanation of Exercise 5's class (its ``reason`` line: words and the formula's exponents)."""
    texts = printed_answers(solutions)
    found = set()
    for text in texts.values():
        for t in text if isinstance(text, list) else [text]:
            found.update(n for line in t.splitlines() if not line.startswith("reason")
                         for n in numbers_in(line))
    return found


def data_numbers(variant: dict) -> set[str]:
    """The numbers of the variant's data as typed (``"0.5"``, ``"40"``; ``"pi/2"`` gives ``2``)."""
    found = set()

    def walk(value):
        if isinstance(value, dict):
            for v in value.values():
                walk(v)
        elif isinstance(value, list):
            for v in value:
                walk(v)
        else:
            found.update(numbers_in(str(value)))

    walk(variant["data"])
    return found


def leaked_numbers(text: str, solutions: dict, variant: dict) -> set[str]:
    """The answers' numbers (:func:`answer_numbers`) that ``text`` (a paper, which must hold none)
    shows, less the data's own (:func:`data_numbers`) and the one-digit integers, which every paper
    holds as an exercise's or a figure's number, an exponent or the 2 of ``h/2``, and which cannot
    tell an answer (an integer answer such as ``n_el = 2`` is not leaked by "Fig. 2")."""
    found = set(numbers_in(text)) & answer_numbers(solutions)
    return {n for n in found - data_numbers(variant) if not re.fullmatch(r"-?\d", n)}


# ------------------------------------------------------------------ text to HTML
def _inline(text: str) -> str:
    """One line of Markdown as HTML: escaped, ``code`` spans, ``**strong**``; the inline math stays for MathJax."""
    parts = re.split(r"(`[^`]*`)", text)
    return "".join(f"<code>{html.escape(p[1:-1], quote=False)}</code>" if p.startswith("`") and p.endswith("`")
                   and len(p) > 1 else re.sub(r"\*\*(.+?)\*\*", r"<strong>\1</strong>", html.escape(p, quote=False))
                   for p in parts)


def markdown_html(text: str) -> str:
    """The Markdown of an exercise's texts as HTML: paragraphs, lists (each line starting with a
    dash and a space) and pipe tables, the math left in its dollar signs for MathJax (what the
    specifications write)."""
    out = []
    for block in re.split(r"\n\s*\n", text.strip()):
        lines = [line.rstrip() for line in block.strip().split("\n")]
        if all(line.startswith("- ") for line in lines):
            out.append("<ul>" + "".join(f"<li>{_inline(line[2:])}</li>" for line in lines) + "</ul>")
        elif all(line.startswith("|") for line in lines) and len(lines) >= 2:
            rows = [[c.strip() for c in line.strip("|").split("|")] for line in lines]
            head, body = rows[0], [r for r in rows[1:] if not all(set(c) <= set("-: ") for c in r)]
            out.append("<table><thead><tr>" + "".join(f"<th>{_inline(c)}</th>" for c in head) + "</tr></thead><tbody>"
                       + "".join("<tr>" + "".join(f"<td>{_inline(c)}</td>" for c in r) + "</tr>" for r in body)
                       + "</tbody></table>")
        else:
            out.append(f"<p>{_inline(' '.join(lines))}</p>")
    return "\n".join(out)


# ------------------------------------------------------------------ the two pages
_CSS = """
@page { size: A4; margin: 16mm 16mm 18mm 16mm; }
html { font: 10.5pt/1.4 "DejaVu Serif", "Liberation Serif", serif; color: #000; }
body { margin: 0; }
header { border-bottom: 1.5pt solid #000; padding-bottom: 3mm; margin-bottom: 5mm; }
header .course { font: bold 18pt sans-serif; margin: 0; }
header .test { font: 13pt sans-serif; margin: 1mm 0 3mm; }
header table { border-collapse: collapse; font-size: 10.5pt; margin: 0; }
header td { padding: 2.5mm 0 0.5mm; vertical-align: bottom; height: 5mm; }
header td.label { width: 26mm; }
header td.blank, header td.value { width: 95mm; }
header .rules { margin: 3mm 0 0; }
h2 { font: bold 12.5pt sans-serif; margin: 6mm 0 2mm; break-after: avoid; page-break-after: avoid; }
h3 { font: bold 10.5pt sans-serif; margin: 3.5mm 0 1mm; break-after: avoid; page-break-after: avoid; }
p, ul { margin: 1.5mm 0; }
figure { margin: 3mm 0; text-align: center; break-inside: avoid; page-break-inside: avoid; }
figure img { max-width: 100%; max-height: 95mm; }
figcaption { font-size: 9.5pt; margin-top: 1mm; }
pre { font: 9pt/1.3 "DejaVu Sans Mono", monospace; background: #f3f3f3; border: 0.5pt solid #bbb;
      padding: 2mm 3mm; white-space: pre-wrap; overflow-wrap: anywhere; break-inside: avoid; }
table { border-collapse: collapse; margin: 2mm 0; }
th, td { border: 0.5pt solid #999; padding: 0.8mm 2.5mm; }
header table td { border: none; }
header table td.blank { border-bottom: 0.6pt solid #000; }
.statement { font-size: 9.5pt; color: #333; border-left: 2pt solid #bbb; padding-left: 3mm; }
.class { font-weight: bold; }
.space { border: 0.5pt dashed #aaa; height: 28mm; margin: 3mm 0 0; break-inside: avoid; }
mjx-container[display="true"] { overflow: hidden; }
"""


def _document(title: str, body: str, mathjax: str | None) -> str:
    script = ("<script>window.MathJax = {tex: {inlineMath: [['$', '$']], displayMath: [['$$', '$$']]}, "
              "options: {enableMenu: false}};</script>\n"
              f'<script src="{html.escape(mathjax)}"></script>' if mathjax else "")
    return (f'<!doctype html>\n<html lang="en"><head><meta charset="utf-8"><title>{html.escape(title)}</title>\n'
            f"<style>{_CSS}</style>\n{script}</head>\n<body>\n{body}\n</body></html>\n")


def _figures(e, role: str, figure_dir: str) -> str:
    out = []
    for k, (r, f, caption) in enumerate(e.figures, start=1):
        if r == role:
            from .variants import ALT

            out.append(f'<figure><img src="{html.escape(figure_dir)}/{html.escape(f)}" alt="{html.escape(ALT[f])}">'
                       f"<figcaption>Fig. E{e.number}.{k} — {_inline(caption)}</figcaption></figure>")
    return "\n".join(out)


def _title(variant: dict) -> str:
    return variant.get("title") or f"Practice variant, seed {variant['seed']}"


def paper_html(variant: dict, exercises: list, figure_dir: str = "figures", mathjax: str | None = None,
               date: str | None = None) -> str:
    """The exam paper as an HTML page: the header, then each exercise's statement with its data
    and statement figures (``exercises``: :func:`robotics1.variants.build`). ``date``: the date
    printed (the exam's own for the exam; otherwise a blank line to fill in); ``mathjax``: the
    URL of MathJax's ``tex-chtml.js`` (None: no script, for reading the page's text)."""
    exam_itself = variant.get("seed") is None
    date = date or (EXAM["date"] if exam_itself else None)
    test = EXAM["test"] if exam_itself else f"{EXAM['test']} — practice paper (seed {variant['seed']})"
    fields = "".join(f'<tr><td class="label">{label}</td>'
                     + (f'<td class="value">{html.escape(value)}</td>' if value else '<td class="blank"></td>') + "</tr>"
                     for label, value in (("Date:", date), ("Name:", None), ("Student ID:", None)))
    head = (f'<header><p class="course">{html.escape(EXAM["course"])}</p><p class="test">{html.escape(test)}</p>'
            f"<table>{fields}</table>"
            f'<p class="rules"><strong>Duration:</strong> {html.escape(EXAM["duration"])}. '
            f"<strong>Rules:</strong> {html.escape(EXAM['rules'])}</p></header>")
    body = [head]
    for e in exercises:
        body.append(f'<section class="exercise"><h2>Exercise {e.number} — {html.escape(e.title)}</h2>\n'
                    f"{markdown_html(e.statement)}\n{_figures(e, 'statement', figure_dir)}</section>")
    return _document(f"{EXAM['course']} — {test}", "\n".join(body), mathjax)


def _classes(e, answers) -> list[str]:
    """The class of each inverse problem of an exercise, as lines (Markdown)."""
    if isinstance(answers, list):        # Exercise 5: one per target
        return [f"$\\boldsymbol{{r}}_{{d{k}}}$: **{a['kind']}**" for k, a in enumerate(answers, start=1)]
    if "kind" in answers:                # Exercise 1: the YXY angles
        return [f"the YXY angles: **{answers['kind']}** ($\\sigma = {answers['sigma']:.4f}$)"]
    return []


def key_html(variant: dict, exercises: list, solutions: dict, figure_dir: str = "figures",
             mathjax: str | None = None) -> str:
    """The answer key as an HTML page: per exercise its statement (the data), the class of each
    inverse problem, every answer as ``robotics1 solve`` prints it (:func:`printed_answers`), the
    key steps with the solution figures, and the independent checks passed."""
    from .variants import answers_of, check_markdown

    printed, answers = printed_answers(solutions), answers_of(solutions)
    title = f"{EXAM['course']} — answer key: {_title(variant)}"
    source = variant.get("source") or f"`./run variant --seed {variant['seed']}`"
    body = [f'<header><p class="course">{html.escape(EXAM["course"])} — answer key</p>'
            f'<p class="test">{html.escape(_title(variant))}: {_inline(source)}</p>'
            "<p>Every answer is computed by <code>robotics1 solve</code> (the functions the book's chapters use) "
            "and verified by an independent route before this key is written. Numbers to 4 decimals.</p></header>"]
    for e in exercises:
        ex = f"ex{e.number}"
        part = [f'<section class="exercise"><h2>Exercise {e.number} — {html.escape(e.title)}</h2>',
                f'<div class="statement">{markdown_html(e.statement)}</div>']
        classes = _classes(e, answers[ex])
        if classes:
            part.append("<h3>Class of the inverse problem</h3>" + markdown_html("\n".join(f"- {c}" for c in classes)))
        part.append("<h3>Answers (<code>robotics1 solve</code>)</h3>")
        texts = printed[ex] if isinstance(printed[ex], list) else [printed[ex]]
        for k, text in enumerate(texts, start=1):
            label = f"r_d{k}:\n" if len(texts) > 1 else ""
            part.append(f"<pre>{html.escape(label + text, quote=False)}</pre>")
        part.append(f"<h3>Key steps</h3>\n{markdown_html(e.solution)}\n{_figures(e, 'solution', figure_dir)}")
        if getattr(e, "checks", None):
            # the checks' symbols as math, as on the Practice pages
            items = "\n".join(f"- {check_markdown(c, escape=False)}" for c in e.checks)
            part.append("<h3>Checked independently</h3>" + markdown_html(items))
        body.append("\n".join(part) + "</section>")
    return _document(title, "\n".join(body), mathjax)


# ------------------------------------------------------------------ what printing needs
def find_chromium() -> str | None:
    """The Chromium binary: ``ROBOTICS1_CHROMIUM``, or ``chromium`` on the PATH (Debian's)."""
    named = os.environ.get("ROBOTICS1_CHROMIUM")
    if named:
        return named if pathlib.Path(named).exists() else None
    return shutil.which("chromium") or shutil.which("chromium-browser")


def find_mathjax() -> pathlib.Path | None:
    """MathJax 3's ``es5/tex-chtml.js``: in the folder ``ROBOTICS1_MATHJAX`` (MathJax's package
    folder or its ``es5``), else in ``node_modules/mathjax`` of the repository this module lies
    in, or of the current folder."""
    named = os.environ.get("ROBOTICS1_MATHJAX")
    if named:
        roots = [pathlib.Path(named)]
    else:
        here = pathlib.Path(__file__).resolve()
        roots = [p / "node_modules" / "mathjax" for p in (here.parents[2], pathlib.Path.cwd())]
    for root in roots:
        for candidate in (root / "es5" / "tex-chtml.js", root / "tex-chtml.js"):
            if candidate.is_file():
                return candidate
    return None


def require() -> tuple[str, pathlib.Path]:
    """Chromium and MathJax, found, and playwright importable; else a :class:`PaperError` naming
    everything missing and how to get it."""
    missing = []
    try:
        import playwright.sync_api  # noqa: F401
    except ImportError:
        missing.append("the Python package playwright (pip install playwright; it drives Chromium)")
    chromium = find_chromium()
    if chromium is None:
        named = os.environ.get("ROBOTICS1_CHROMIUM")
        missing.append(f"Chromium: ROBOTICS1_CHROMIUM={named} does not exist" if named else
                       "Chromium (Debian: apt-get install chromium; or set ROBOTICS1_CHROMIUM to its binary)")
    mathjax = find_mathjax()
    if mathjax is None:
        missing.append("MathJax 3 (in the repository: npm ci; or set ROBOTICS1_MATHJAX to a folder holding "
                       "es5/tex-chtml.js)")
    if missing:
        raise PaperError("cannot print the PDFs without " + "; ".join(missing) + ".")
    return chromium, mathjax


# ------------------------------------------------------------------ printing
ARGS = ["--no-sandbox", "--disable-gpu", "--no-first-run", "--disable-background-networking",
        "--disable-component-update", "--disable-sync", "--host-resolver-rules=MAP * ~NOTFOUND"]
MARGIN = {"top": "16mm", "bottom": "18mm", "left": "16mm", "right": "16mm"}     # as _CSS's @page
TIMEOUT_MS = 60_000

_READY = """async () => {
    const mj = window.MathJax;
    if (!(mj && mj.startup && mj.startup.promise)) return {mathjax: false};
    await mj.startup.promise;
    await document.fonts.ready;
    await Promise.all([...document.images].map(img => img.complete ? null :
        new Promise(done => { img.onload = img.onerror = done; })));
    const right = document.body.getBoundingClientRect().right + 1;
    const wide = [...document.body.querySelectorAll('*')].filter(el => {
        const r = el.getBoundingClientRect();
        return r.width > 0 && r.right > right && !el.closest('mjx-assistive-mml');
    }).map(el => `${el.tagName.toLowerCase()} ${Math.round(el.getBoundingClientRect().right - right)} px: ` +
                 (el.textContent || '').trim().slice(0, 40));
    const text = document.body.innerText;
    return {mathjax: true, formulas: document.querySelectorAll('mjx-container').length,
            errors: document.querySelectorAll('mjx-merror').length,
            dollars: [...document.querySelectorAll('p, li, td, figcaption')].filter(
                el => !el.closest('pre') && /\\$/.test([...el.childNodes].filter(n => n.nodeType === 3)
                                                           .map(n => n.textContent).join(''))).length,
            broken: [...document.images].filter(img => !img.naturalWidth).map(img => img.src),
            wide: wide.slice(0, 5)};
}"""


def _footer(label: str) -> str:
    return ('<div style="font: 8pt sans-serif; color: #444; width: 100%; text-align: center;">'
            f'{html.escape(label)} — <span class="pageNumber"></span> / <span class="totalPages"></span></div>')


def offline_context(browser, width: int = 794):
    """A browser context for printing on A4 (``width``: the layout width, 794 CSS px = 210 mm),
    offline: only ``file:``, ``data:``, ``blob:`` and ``about:`` requests go through, every other
    one is aborted and listed in the returned list (the book's PDF and the paper both use it).
    Returns ``(context, blocked)``."""
    context = browser.new_context(offline=True, service_workers="block", viewport={"width": width, "height": 1123})
    context.set_default_timeout(TIMEOUT_MS)
    blocked: list = []

    def route(r):
        if r.request.url.startswith(("file:", "data:", "blob:", "about:")):
            r.continue_()
        else:
            blocked.append(r.request.url)
            r.abort("internetdisconnected")

    context.route("**/*", route)
    return context, blocked


def print_pdf(page_html: pathlib.Path, pdf: pathlib.Path, footer: str, browser=None, chromium: str | None = None) -> dict:
    """Print the HTML page ``page_html`` (its files beside it) to ``pdf`` with Chromium, A4,
    offline, numbered "``footer`` — k / N" at each page's foot; what was checked before printing
    (formulas typeset, images loaded, nothing wider than the paper) as a dict.

    ``browser``: a playwright Chromium already running (the tests pass theirs); by default one
    is started here (``chromium``: its binary)."""
    if browser is None:
        from playwright.sync_api import sync_playwright

        with sync_playwright() as pw:
            browser = pw.chromium.launch(executable_path=chromium or find_chromium(), args=ARGS, headless=True)
            try:
                return print_pdf(page_html, pdf, footer, browser=browser)
            finally:
                browser.close()
    context, blocked = offline_context(browser)
    try:
        page = context.new_page()
        page.emulate_media(media="print")
        page.goto(page_html.resolve().as_uri(), wait_until="load")
        facts = page.evaluate(_READY)
        name = page_html.name
        if not facts["mathjax"]:
            raise PaperError(f"{name}: MathJax did not start (its script did not load)")
        if facts["errors"] or facts["dollars"]:
            raise PaperError(f"{name}: formulas left untypeset: {facts}")
        if facts["broken"]:
            raise PaperError(f"{name}: images that did not load: {facts['broken']}")
        if facts["wide"]:
            raise PaperError(f"{name}: content wider than the paper (it would be cut): {facts['wide']}")
        if blocked:
            raise PaperError(f"{name}: requests to the network: {blocked[:5]}")
        data = page.pdf(format="A4", margin=MARGIN, print_background=True, prefer_css_page_size=True,
                        display_header_footer=True, header_template="<span></span>", footer_template=_footer(footer),
                        tagged=True, outline=False)
    finally:
        context.close()
    pdf.write_bytes(data)
    from pypdf import PdfReader

    facts["pages"] = len(PdfReader(io.BytesIO(data)).pages)
    facts["bytes"] = len(data)
    return facts


def write_paper(variant: dict, solutions: dict, checks: dict, out: pathlib.Path, date: str | None = None,
                browser=None) -> dict:
    """Write ``out/exam.pdf`` and ``out/answers.pdf`` (and their pages in ``out/paper/``: the two
    HTML files and ``figures/`` at :data:`PAPER_DPI`) for a variant already solved and checked
    (:func:`robotics1.variants.make`, or :func:`exam_variant` solved); what each print checked,
    with its page count and size, by file name."""
    from . import variants

    chromium, mathjax = require()
    folder = out / "paper"
    if folder.exists():
        shutil.rmtree(folder)
    figs = variants.figures(variant, solutions, folder / "figures", dpi=PAPER_DPI)
    exercises = variants.build(variant, solutions, checks, figs)
    url = mathjax.resolve().as_uri()
    (folder / "exam.html").write_text(paper_html(variant, exercises, "figures", url, date), encoding="utf-8")
    (folder / "answers.html").write_text(key_html(variant, exercises, solutions, "figures", url), encoding="utf-8")
    label = f"{EXAM['course']} — {_title(variant)}"
    jobs = [("exam.pdf", folder / "exam.html", label), ("answers.pdf", folder / "answers.html", f"{label} — answer key")]
    if browser is not None:
        return {name: print_pdf(page, out / name, footer, browser) for name, page, footer in jobs}
    from playwright.sync_api import sync_playwright

    with sync_playwright() as pw:
        browser = pw.chromium.launch(executable_path=chromium, args=ARGS, headless=True)
        try:
            return {name: print_pdf(page, out / name, footer, browser) for name, page, footer in jobs}
        finally:
            browser.close()
