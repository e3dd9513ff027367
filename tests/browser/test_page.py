"""The page a student reads (issue 11): whole answers, nothing before its solution, legible
figures, a phone layout, working navigation, accessible, light.

Every chapter page is checked at 1280 px (a laptop) and at 390 px (a phone), on the copy of
the build opened from disk with the network blocked (``conftest.py``).

What a chapter does not satisfy yet is marked, chapter by chapter, in ``PENDING`` below as a
strict xfail: the suite passes while the chapter still has the defect and fails as soon as
it is fixed, so that whoever fixes it also removes the entry (the flip is part of the fix).
"""

from __future__ import annotations

import base64
import functools
import math
import os
import re
import struct
import urllib.parse
import zlib

import pytest

from tools.book_pages import PAGES, ROOT, WIDTHS, local_path, recheck_scroll
CHAPTERS = [p for p in PAGES if re.fullmatch(r".*exercise\d+", p)]
PRACTICE = [p for p in PAGES if re.fullmatch(r"book/practice/seed-\d+", p)]
NEW_SET = [p for p in PAGES if p == "book/practice/new"]     # a set drawn in the page
MIN_TEXT_PX = 11.0             # smallest text in a figure, in CSS px at its displayed width at 1280
FONT_CHUNK = "robotics1:min-text-pt"   # PNG tEXt chunk: smallest font size in the image, in points
AXE = ROOT / "node_modules" / "axe-core" / "axe.min.js"

# ------------------------------------------------------------------ what is not done yet
# (test, page) -> why it fails today. Remove the entry with the fix (strict xfail).
PENDING: dict[tuple[str, str], str] = {}
PENDING = {k: v for k, v in PENDING.items() if k[1] in PAGES}


if os.environ.get("ROBOTICS1_PUNCH_LIST"):   # every check as a plain test: the full punch list
    PENDING.clear()


def pages_for(test: str, names: list[str]) -> list:
    return [pytest.param(n, id=n, marks=pytest.mark.xfail(strict=True, reason=PENDING[(test, n)]))
            if (test, n) in PENDING else pytest.param(n, id=n) for n in names]


# ------------------------------------------------------------------ the exam's answers
# The numbers of the official solution (/work/shared/exam, "Solution"), none of which the
# statements contain. A number on the page counts when its magnitude rounds to the answer's
# with at least the answer's decimals (1.36677 shows 1.3668); integers count as whole tokens.
ANSWERS = {
    "1": ["0.8598", "0.4495", "0.2424", "-0.3624", "0.2026", "0.9097", "0.3598", "-0.8700", "0.3371",
          "-2.7625", "1.3668", "2.6647", "0.3791", "-0.4769", "0.9793"],
    "2": ["0.5632", "0.6579", "-0.3251", "-0.3798", "0.7597", "-0.6503", "-1.1740", "0.9665"],
    "3": [],   # symbolic answers, see ANSWER_TEX
    "4": ["0.284", "352", "144000", "36000", "-0.056", "-0.349"],
    "5": ["1.9718", "5.0607", "2.6220", "-0.4010"],
}
# Answers that are formulas: searched in the TeX of the visible math and in the text, after
# normalization (no spaces, braces, parentheses, backslashes, \left/\right; lower case).
ANSWER_TEX = {
    "3": ["lsinq3", "lcosq3"],                       # the direct kinematics q2 - L sin q3, q1 + L cos q3
    "5": ["s1q3+lc1c4",                              # 0T4: its p_x = s1 q3 + L c1 c4 (c_i = cos q_i)
          "pylcosalpha+pxq3"],                       # q1 = ATAN2{p_y L cos(alpha) + p_x q3, ...}
}
NUMBER = re.compile(r"(?<![\w.])[-−]?\d+(?:[.,]\d+)?(?![\w.])")


def normalize_tex(text: str) -> str:
    text = re.sub(r"\\(left|right|mathrm|operatorname|,|;|!|quad|qquad)", "", text)
    return re.sub(r"[\s{}()\\_\[\]]", "", text).lower().replace("−", "-")


def answers_in(text: str, chapter: str) -> list[str]:
    found = []
    numbers = [m.group(0).replace("−", "-") for m in NUMBER.finditer(text.replace("\u2009", "").replace("\\,", ""))]
    for answer in ANSWERS.get(chapter, []):
        value = float(answer)
        decimals = len(answer.split(".")[1]) if "." in answer else 0
        for token in numbers:
            t = token.replace(",", ".")
            shown = len(t.split(".")[1]) if "." in t else 0
            if shown < decimals or (decimals == 0 and shown):
                continue
            # magnitudes: a sign may be typeset apart from its number ("- 0.4010")
            if abs(abs(float(t)) - abs(value)) <= 0.5 * 10 ** -decimals + 1e-12:
                found.append(f"{answer} (as {token})")
                break
    flat = normalize_tex(text)
    found += [f"formula {f}" for f in ANSWER_TEX.get(chapter, []) if f in flat]
    return found


def test_answer_matcher():
    """The matcher itself: rounding, decimals, signs, integers as whole tokens, formulas."""
    assert answers_in("R = 0.85977 and 1.37", "1") == ["0.8598 (as 0.85977)"]
    assert answers_in("0.86 0.4494 chi 1,3668", "1") == ["1.3668 (as 1,3668)"]
    assert answers_in("N = 144000 pulses, 3521", "4") == ["144000 (as 144000)"]
    assert answers_in("q = −0.40101", "5") == ["-0.4010 (as -0.40101)"]
    assert answers_in(r"p = q_{2} - L \sin{\left(q_{3} \right)}", "3") == ["formula lsinq3"]
    assert answers_in("r_m = 0.5, J_m = 7.1e-4, 10 Nm, 0.01 deg, 100 pulses", "4") == []


# ------------------------------------------------------------------ pages at both widths

@pytest.fixture(scope="session")
def at(pages):
    """at(width label, page, state="closed") -> the shared page (conftest's ``pages``)."""
    return lambda label, name, state="closed": pages(name, label, state)


@pytest.fixture
def clicked(fresh):
    """clicked(width label, page) -> a page opened for this test alone (it clicks)."""
    return lambda label, name: fresh(name, width=label)


# JavaScript: the text a reader sees, with the TeX source of each visible formula.
VISIBLE_TEXT = """() => {
    const seen = el => el.checkVisibility({checkOpacity: true, checkVisibilityCSS: true})
                       && el.getBoundingClientRect().height > 0 && el.getBoundingClientRect().width > 0
                       && !el.closest('.toggle-hidden, details:not([open]) > :not(summary)');
    const article = document.querySelector('.bd-article');
    const parts = [];
    const walker = document.createTreeWalker(article, NodeFilter.SHOW_TEXT);
    for (let n = walker.nextNode(); n; n = walker.nextNode()) {
        const el = n.parentElement;
        if (!el || el.closest('mjx-container, script, style') || !n.textContent.trim()) continue;
        if (seen(el)) parts.push(n.textContent);
    }
    const doc = window.MathJax && MathJax.startup && MathJax.startup.document;
    if (doc) {
        for (const item of doc.math) {
            const root = item.typesetRoot;
            // a formula that waits to be typeset (ui/lazy) has no size yet: its place decides
            const shown = root && (root.querySelector('mjx-lazy')
                ? root.checkVisibility() && !root.closest('.toggle-hidden, details:not([open]) > :not(summary)')
                : seen(root));
            if (root && article.contains(root) && shown) parts.push(item.math);
        }
    }
    for (const img of article.querySelectorAll('img')) {
        if (seen(img) && img.alt) parts.push(img.alt);
    }
    return parts.join('\\n');
}"""


# ------------------------------------------------------------------ layout

@pytest.mark.parametrize("name", PAGES)
def test_phone_page_never_scrolls_sideways(at, name):
    """At 390 px the page is as wide as the screen; wide things scroll in their own box."""
    page = at("phone", name).page
    widths = page.evaluate("""() => ({page: document.documentElement.scrollWidth, screen: window.innerWidth,
        culprits: [...document.querySelectorAll('.bd-article *')].filter(e => e.getBoundingClientRect().right > window.innerWidth + 1
                  && !e.closest('[data-book-scroll], .pst-scrollable-table-container, pre, .cell_output')
                  && e.checkVisibility()).slice(0, 5).map(e => e.tagName + '.' + e.className)})""")
    assert widths["page"] <= widths["screen"], \
        f"{name}: the page is {widths['page']} px wide on a {widths['screen']} px screen: {widths['culprits']}"


@pytest.mark.parametrize("name", CHAPTERS + PRACTICE + NEW_SET)
def test_widgets_and_answer_boxes_fit_their_column_on_a_phone(at, name):
    """At 390 px with every solution open, nothing of a live widget (controls, read-outs, its
    drawing), of an answer form (labels, boxes, verdicts, hints) or of a new set's figure or
    solution step pokes out of it, and none pokes out of the text column."""
    page = at("phone", name, "open").page
    out = page.evaluate("""() => {
        const column = document.querySelector('.bd-article').getBoundingClientRect(), bad = [];
        for (const root of document.querySelectorAll('.bd-article .r1-live, .bd-article form.check-answer, '
                                                     + '.bd-article .r1-newset-figure, .bd-article .r1-newset-step')) {
            if (!root.checkVisibility()) continue;
            const box = root.getBoundingClientRect();
            if (box.left < column.left - 1 || box.right > column.right + 1)
                bad.push(`${root.className} ${Math.round(box.left)}..${Math.round(box.right)} outside the column`);
            for (const el of root.querySelectorAll('*')) {
                // an SVG clips what it draws to its own box: the svg element is checked, not its shapes
                if (el.tagName === 'OPTION' || el.ownerSVGElement || !el.checkVisibility()
                    || el.closest('[data-book-scroll]')) continue;
                const r = el.getBoundingClientRect();
                if (r.width && (r.left < box.left - 1 || r.right > box.right + 1))
                    bad.push(`${el.tagName}.${el.className.baseVal ?? el.className} in ${root.className}: `
                             + `${Math.round(r.left)}..${Math.round(r.right)} outside ${Math.round(box.left)}..${Math.round(box.right)}`);
            }
        }
        return bad;
    }""")
    assert not out, f"{name} at 390 px: " + "; ".join(out[:6])


@pytest.mark.parametrize("name", PAGES)
def test_content_column_uses_the_width(at, name):
    """At 1280 px the article column fills the space between the sidebars (the theme's 60em cap is lifted)."""
    page = at("laptop", name).page
    box = page.evaluate("""() => {
        const a = document.querySelector('.bd-article-container').getBoundingClientRect();
        const s = document.querySelector('.bd-sidebar-secondary');
        const p = document.querySelector('.bd-sidebar-primary').getBoundingClientRect();
        const right = s && s.checkVisibility() ? s.getBoundingClientRect().left : window.innerWidth;
        return {article: a.width, free: right - p.right};
    }""")
    assert box["article"] >= box["free"] - 2, f"{name}: article {box['article']:.0f} px of {box['free']:.0f} px free"


# ------------------------------------------------------------------ try first, then look

@pytest.mark.parametrize("name", pages_for("test_no_answer_visible_before_solutions", CHAPTERS))
def test_no_answer_visible_before_solutions(at, name):
    """With every solution closed, none of the exam's answers is in the visible text, math or alt text."""
    chapter = re.search(r"exercise(\d+)", name).group(1)
    page = at("laptop", name).page
    text = page.evaluate(VISIBLE_TEXT)
    found = answers_in(text, chapter)
    assert not found, f"{name}: answers visible with the solutions closed: {found}"


@pytest.mark.parametrize("name", pages_for("test_answers_are_in_the_solutions", CHAPTERS))
def test_answers_are_in_the_solutions(at, name):
    """The answer lists above are the book's: opened, every chapter shows each of its answers
    whole (so the test above cannot pass by searching for numbers the book never prints)."""
    chapter = re.search(r"exercise(\d+)", name).group(1)
    text = at("laptop", name, "open").page.evaluate(VISIBLE_TEXT)
    found = {f.split(" (")[0] for f in answers_in(text, chapter)}
    want = set(ANSWERS.get(chapter, [])) | {f"formula {f}" for f in ANSWER_TEX.get(chapter, [])}
    assert not want - found, \
        f"{name}: answers the opened chapter does not show (fix the list or the chapter): {sorted(want - found)}"


@pytest.mark.parametrize("name", pages_for("test_each_step_ends_with_a_result_box", CHAPTERS))
def test_each_step_ends_with_a_result_box(at, name):
    """Each "Step" section holds its result in a marked box (admonition of class "result")."""
    page = at("laptop", name).page
    steps = page.evaluate("""() => [...document.querySelectorAll('.bd-article section')]
        .filter(s => /^Step\\b/.test((s.querySelector(':scope > h2') || {}).textContent || ''))
        .map(s => ({title: s.querySelector(':scope > h2').textContent.replace('#', '').trim().slice(0, 50),
                    results: s.querySelectorAll('.admonition.result').length}))""")
    assert steps, f"{name}: no Step sections"
    bare = [s["title"] for s in steps if not s["results"]]
    assert not bare, f"{name}: steps without a result box: {bare}"


# ------------------------------------------------------------------ code in its place

CODE_AND_PROSE = """() => {
    const seen = el => el.checkVisibility({checkOpacity: true, checkVisibilityCSS: true})
                       && el.getBoundingClientRect().height > 0;
    let code = 0, prose = 0;
    for (const pre of document.querySelectorAll('.bd-article .cell_input pre')) {
        if (seen(pre)) code += pre.textContent.replace(/\\n$/, '').split('\\n').length;
    }
    for (const el of document.querySelectorAll('.bd-article p, .bd-article li > p, .bd-article li:not(:has(p)), .bd-article dd, .bd-article .math.notranslate.nohighlight')) {
        // a live widget's labels and results (.r1-live) are a cell's output, computed in the page, not prose
        if (!seen(el) || el.closest('.cell_input, .cell_output, .r1-live, pre, nav, table')) continue;
        const lh = parseFloat(getComputedStyle(el).lineHeight) || 24;
        prose += Math.max(1, Math.round(el.getBoundingClientRect().height / lh));
    }
    return {code, prose};
}"""


# ------------------------------------------------------------------ figures

def png_info(data: bytes) -> dict:
    """Width, dpi (pHYs) and tEXt chunks of a PNG."""
    if data[:8] != b"\x89PNG\r\n\x1a\n":
        return {}
    info, pos, text = {}, 8, {}
    while pos + 8 <= len(data):
        length, kind = struct.unpack(">I4s", data[pos:pos + 8])
        body = data[pos + 8:pos + 8 + length]
        if kind == b"IHDR":
            info["width"], info["height"] = struct.unpack(">II", body[:8])
        elif kind == b"pHYs":
            ppu, _, unit = struct.unpack(">IIB", body[:9])
            if unit == 1:
                info["dpi"] = ppu * 0.0254
        elif kind == b"tEXt":
            key, _, value = body.partition(b"\0")
            text[key.decode("latin-1")] = value.decode("latin-1")
        elif kind == b"iTXt":
            key, _, rest = body.partition(b"\0")
            flag, rest = rest[0], rest[2:]
            _, _, rest = rest.partition(b"\0")
            _, _, value = rest.partition(b"\0")
            text[key.decode("latin-1")] = (zlib.decompress(value) if flag else value).decode("utf-8")
        elif kind == b"IEND":
            break
        pos += 12 + length
    info["text"] = text
    return info


def image_bytes(book, name: str, src: str) -> bytes | None:
    if src.startswith("data:"):
        head, _, payload = src.partition(",")
        return base64.b64decode(payload) if ";base64" in head else urllib.parse.unquote_to_bytes(payload)
    path = urllib.parse.urlsplit(src)
    if path.scheme == "file":
        p = local_path(src)
        return p.read_bytes() if p and p.is_file() else None
    return None


FRAME = re.compile(r'frames\[(\d+)\] = "(data:image/[a-z]+;base64,[^"]*)"', re.S)


@functools.lru_cache(maxsize=None)
def animation_frames(book, name: str) -> list[list[bytes]]:
    """The frames of each animation player of a page, in page order (from the HTML)."""
    html = (book / f"{name}.html").read_text(encoding="utf-8")
    players = []
    for chunk in html.split('<div class="animation">')[1:]:
        frames = [base64.b64decode(src.split(",", 1)[1].replace("\\\n", "").replace("\n", ""))
                  for _, src in FRAME.findall(chunk.split('<div class="animation">')[0])]
        players.append(frames)
    return players


def text_px(info: dict, displayed_width: float) -> float | None:
    pt = info.get("text", {}).get(FONT_CHUNK)
    if pt is None or "dpi" not in info or not info.get("width"):
        return None
    return float(pt) / 72 * info["dpi"] * displayed_width / info["width"]


def test_text_px_arithmetic():
    """10 pt at 100 dpi is 13.9 image px; shown at half its natural width, 6.9 px."""
    info = {"text": {FONT_CHUNK: "10"}, "dpi": 100.0, "width": 800}
    assert math.isclose(text_px(info, 400), 10 / 72 * 100 / 2)
    assert text_px({"text": {}, "dpi": 100.0, "width": 800}, 400) is None


@pytest.mark.parametrize("name", pages_for("test_every_image_has_alt_text", CHAPTERS + PRACTICE + NEW_SET))
def test_every_image_has_alt_text(at, name):
    """Every image (figures, outputs, animation frames, a drawn set's SVG figures) says what it
    shows: an alt text (or an SVG's label) of a few words."""
    page = at("laptop", name, "open").page
    bare = page.evaluate("""() => [...document.querySelectorAll('.bd-article img, .bd-article svg.r1-figure')]
        .filter(img => (img.getAttribute('alt') || img.getAttribute('aria-label') || '').trim().split(/\\s+/).length < 3)
        .map(img => (img.closest('figure') && img.closest('figure').id) || img.id || (img.src || '').slice(-30))""")
    assert not bare, f"{name}: images without a descriptive alt text: {bare}"


@pytest.mark.parametrize("name", pages_for("test_player_controls_named", CHAPTERS))
def test_player_controls_named(at, name):
    """Each button and slider of an animation player has an accessible name."""
    page = at("laptop", name).page
    unnamed = page.evaluate("""() => [...document.querySelectorAll('.animation button, .animation input')]
        .filter(el => {
            const byLabel = el.id && document.querySelector(`label[for="${el.id}"]`);
            return !((el.getAttribute('aria-label') || '').trim() || (el.getAttribute('aria-labelledby') || '').trim()
                     || (byLabel && byLabel.textContent.trim()) || (el.tagName === 'BUTTON' && el.title));
        }).map(el => el.tagName + (el.type ? '[' + el.type + ']' : ''))""")
    if not page.locator(".animation").count():
        pytest.skip("no animation")
    assert not unnamed, f"{name}: player controls without a name: {unnamed}"


# ------------------------------------------------------------------ navigation

@pytest.mark.parametrize("label", WIDTHS)
@pytest.mark.parametrize("name", ["book/intro", CHAPTERS[0]] if CHAPTERS else ["book/intro"])
def test_sidebar_toggles_work(clicked, label, name):
    """The chapter list (☰) and the page contents can be hidden and shown (1280 px) or opened
    in a panel (390 px), by a real click on the visible toggle."""
    visit = clicked(label, name)
    page = visit.page
    primary = page.locator(".bd-header-article .primary-toggle")
    assert primary.is_visible(), f"{name} at {label}: no visible ☰ toggle"
    nav = "nav.bd-docs-nav a.reference.internal"
    if label == "laptop":
        sidebar = page.locator("#pst-primary-sidebar")
        assert sidebar.is_visible()
        primary.click()
        page.wait_for_function("() => !document.querySelector('#pst-primary-sidebar').checkVisibility({checkVisibilityCSS: true})")
        primary.click()
        page.wait_for_function("() => document.querySelector('#pst-primary-sidebar').checkVisibility({checkVisibilityCSS: true})")
        toc = page.locator("#pst-secondary-sidebar nav.page-toc")
        if page.locator("#pst-secondary-sidebar").count():
            assert toc.is_visible(), f"{name}: the page contents are not shown at 1280 px"
    else:
        assert not page.locator(nav).first.is_visible(), f"{name}: the chapter list should start closed on a phone"
        primary.click()
        page.wait_for_function("() => document.querySelector('#pst-primary-sidebar-modal').open")
        links = page.locator(f"#pst-primary-sidebar-modal {nav}")
        assert links.count() >= len(PAGES) - 1 and links.first.is_visible(), f"{name}: the chapter list does not open"
        page.keyboard.press("Escape")
        page.wait_for_function("() => !document.querySelector('#pst-primary-sidebar-modal').open")
        secondary = page.locator(".bd-header-article .secondary-toggle")
        if page.locator("#pst-secondary-sidebar nav.page-toc").count():
            assert secondary.is_visible(), f"{name}: no visible page-contents toggle on a phone"
            secondary.click()
            page.wait_for_function("() => document.querySelector('#pst-secondary-sidebar-modal').open")
            assert page.locator("#pst-secondary-sidebar-modal nav.page-toc a").first.is_visible()
            page.keyboard.press("Escape")
    assert not visit.problems(), "; ".join(visit.problems())


@pytest.mark.parametrize("label", WIDTHS)
@pytest.mark.parametrize("name", PAGES)
def test_one_search_box(at, label, name):
    """One search entry point is visible (the sidebar's field, or the header's button on a phone)."""
    page = at(label, name).page
    boxes = page.evaluate("""() => [...document.querySelectorAll('.search-button-field, .search-button, form.bd-search')]
        .filter(e => !e.closest('dialog') && e.checkVisibility({checkVisibilityCSS: true, checkOpacity: true})
                     && e.getBoundingClientRect().width > 0).map(e => e.className)""")
    assert len(boxes) == 1, f"{name} at {label}: {len(boxes)} search boxes visible: {boxes}"


@pytest.mark.parametrize("name", PAGES)
def test_icons_come_from_the_subset(at, name):
    """The icons come from the book's cut-down font (_static/icons, tools/icons.py): no page
    loads the theme's full Font Awesome font or fontawesome.js (1.45 MB)."""
    visit = at("laptop", name)
    heavy = [u.rsplit("/", 1)[-1] for u in visit.requests
             if re.search(r"fontawesome\.js|fa-(solid|regular|brands)-\d+\.(woff2?|ttf)", u)]
    assert not heavy, f"{name} loads {heavy}: an icon is missing from the subset (run tools/icons.py)"
    assert any("fa-solid-book.woff" in u for u in visit.requests), f"{name}: the icon subset is not used"


# ------------------------------------------------------------------ accessibility

HAS_SOMETHING_TO_OPEN = """() => !!document.querySelector(
    '.bd-article .solution, .bd-article .toggle-hidden, .bd-article details.toggle-details')"""


@pytest.mark.parametrize("label", WIDTHS)
@pytest.mark.parametrize("name", pages_for("test_axe_no_serious_violations", PAGES))
def test_axe_no_serious_violations(at, label, name):
    """axe-core (npm, pinned in package-lock.json, injected from node_modules) finds no critical
    or serious violation, with the solutions closed and then open."""
    if not AXE.is_file():
        pytest.fail(f"Expected axe-core at {AXE} (./run test installs it with npm ci), got nothing.")
    def page_with_axe(state):
        page = at(label, name, state).page
        if not page.evaluate("() => !!window.axe"):
            page.add_script_tag(content=AXE.read_text(encoding="utf-8"))
        return page

    # MathJax's glyph boxes (mjx-math: thousands of elements, same colours as the text around
    # them) are left out, which makes a run several times faster; the formula containers and
    # the assistive MathML that screen readers read stay in.
    # preload: false: axe would fetch every stylesheet by XMLHttpRequest to read the CSSOM (for
    # css-orientation-lock), which a file:// page refuses (CORS, each file its own origin): the
    # same verdicts, without failed requests in the shared page's record.
    run = """async () => (await axe.run({exclude: [['mjx-math']]}, {resultTypes: ['violations'], preload: false})).violations
        .filter(v => v.impact === 'critical' || v.impact === 'serious')
        .map(v => `${v.impact} ${v.id} (${v.nodes.length}): ${v.nodes.slice(0, 2).map(n => n.target.join(' ')).join(', ')}`)"""
    page = page_with_axe("closed")
    closed = page.evaluate(run)
    # a page with nothing to open (no solution, toggle or folded block) is the same page open:
    # it is checked once
    opened = page_with_axe("open").evaluate(run) if page.evaluate(HAS_SOMETHING_TO_OPEN) else []
    found = sorted(set(closed) | set(opened))
    assert not found, f"{name} at {label}: " + "; ".join(found)


@pytest.mark.parametrize("name", PAGES)
def test_toggle_names_contain_their_hint(at, name):
    """WCAG 2.5.3 (label in name) where axe-core cannot look: each solution toggle shows its hint
    ("Click to show", drawn by sphinx-togglebutton's CSS ::before at 1280 px), and its accessible
    name (its aria-label, _static/book.js) contains that hint, closed and open."""
    names = """() => [...document.querySelectorAll('.bd-article button.toggle-button')].map(b => {
        const c = getComputedStyle(b, '::before').content;
        return {id: b.id, shown: c && c !== 'none' && c !== 'normal' ? JSON.parse(c) : '',
                label: b.getAttribute('aria-label') || ''};
    })"""
    states = ["closed", "open"] if at("laptop", name).page.evaluate(HAS_SOMETHING_TO_OPEN) else ["closed"]
    bad = []
    for state in states:
        for b in at("laptop", name, state).page.evaluate(names):
            if not b["shown"].strip() or b["shown"].strip().lower() not in b["label"].lower():
                bad.append(f"{state} #{b['id']}: shows {b['shown']!r}, named {b['label']!r}")
    assert not bad, f"{name}: " + "; ".join(bad[:3])


# The page scrolled up from its foot to its top, with STOPS stops spread over its height: at
# each, while the theme's "Back to top" button shows, the button is checked where it floats:
# its own background is opaque (then what it floats over cannot change its contrast), nothing
# covers it (the element at its centre is the button), and the contrast of its text on its
# background is at least 4.5:1, worked out by axe-core's own colour functions
# (axe.commons.color: Color, flattenColors, getContrast) from the computed colours.
# axe-core's colour-contrast rule, the independent check, runs on the button at the first stop
# where it shows: axe builds a grid of the whole page's boxes for every run (5 s a run on the
# API page at 390 px, 45 s for 8 stops), and with an opaque button its verdict is the same at
# every stop. The page at the top, as the tests leave it, hides the button: the axe test above
# never sees it.
SCROLLED_UP_CONTRAST = """async (stops) => {
    const button = document.getElementById('pst-back-to-top');
    const frame = () => new Promise(r => requestAnimationFrame(() => requestAnimationFrame(r)));
    const {Color, flattenColors, getContrast} = axe.commons.color;
    const color = css => { const c = new Color(); c.parseString(css); return c; };
    const out = {stops: 0, shown: 0, axe: 0, failures: []};
    const foot = document.documentElement.scrollHeight - innerHeight;
    if (foot < 2) return out;
    window.scrollTo(0, foot);
    await frame();
    for (let k = 1; k <= stops; k++) {
        window.scrollTo(0, Math.max(1, Math.round(foot * (1 - k / stops))));
        await frame();
        out.stops += 1;
        const style = getComputedStyle(button);
        if (style.display === 'none') continue;
        out.shown += 1;
        const at = `at ${Math.round(scrollY)} px`;
        const bg = color(style.backgroundColor);
        if (bg.alpha < 1 || style.opacity !== '1') {
            out.failures.push(`${at}: see-through (background ${style.backgroundColor}, opacity ${style.opacity})`);
            continue;
        }
        const box = button.getBoundingClientRect();
        const top = document.elementFromPoint(box.left + box.width / 2, box.top + box.height / 2);
        if (!top || !button.contains(top)) {
            out.failures.push(`${at}: covered by ${top ? top.tagName + '.' + top.className : 'nothing'}`);
        }
        const ratio = getContrast(bg, flattenColors(color(style.color), bg));   // the text on its background
        if (ratio < 4.5) {
            out.failures.push(`${at}: text contrast ${ratio.toFixed(2)}:1 (${style.color} on ${style.backgroundColor})`);
        }
        if (out.axe === 0) {
            out.axe += 1;
            const r = await axe.run({include: [['#pst-back-to-top']]},
                                    {runOnly: ['color-contrast'], resultTypes: ['violations', 'incomplete'], preload: false});
            for (const v of r.violations) for (const n of v.nodes) out.failures.push(`${at} axe: ${n.failureSummary}`);
            for (const v of r.incomplete) for (const n of v.nodes) out.failures.push(`${at}, axe cannot check: ${n.failureSummary}`);
        }
    }
    window.scrollTo(0, 0);
    return out;
}"""
STOPS = 8


@pytest.mark.parametrize("label", ["phone"])
@pytest.mark.parametrize("name", PAGES)
def test_back_to_top_contrast_when_scrolled(at, label, name):
    """The floating "Back to top" button (below 1200 px, shown while the reader scrolls up)
    is opaque, uncovered and legible wherever it floats (its contrast at STOPS places, axe-core's
    colour-contrast rule at the first: see SCROLLED_UP_CONTRAST), checked
    while scrolling the shared page (open, where there is something to open) up from its foot;
    the page is left at the top, as it was."""
    if not AXE.is_file():
        pytest.fail(f"Expected axe-core at {AXE} (./run test installs it with npm ci), got nothing.")
    page = at(label, name).page
    state = "open" if page.evaluate(HAS_SOMETHING_TO_OPEN) else "closed"
    page = at(label, name, state).page
    if not page.evaluate("() => !!window.axe"):
        page.add_script_tag(content=AXE.read_text(encoding="utf-8"))
    try:
        seen = page.evaluate(SCROLLED_UP_CONTRAST, STOPS)
    finally:
        page.evaluate("() => window.scrollTo(0, 0)")
        page.wait_for_function("() => window.scrollY === 0"
                               " && getComputedStyle(document.getElementById('pst-back-to-top')).display === 'none'")
    assert seen["shown"] == seen["stops"], (
        f"{name} at {label}: the button showed at {seen['shown']} of {seen['stops']} stops scrolling up")
    assert seen["axe"] == 1, f"{name} at {label}: axe-core never ran on the button"
    assert not seen["failures"], f"{name} at {label} ({state}): " + "; ".join(seen["failures"][:3])


# ------------------------------------------------------------------ with the solutions open
# (on the page opened as a reader does: at(..., "open"))

@pytest.mark.parametrize("name", pages_for("test_nothing_wider_than_its_column", CHAPTERS + PRACTICE + NEW_SET))
def test_nothing_wider_than_its_column(at, name):
    """At 1280 px, with every solution open, no display formula, output or table is wider than
    the column: a reader sees each answer whole without scrolling inside it."""
    page = at("laptop", name, "open").page
    recheck_scroll(page)
    wide = page.evaluate("""() => {
        const out = [];
        const check = (el, what) => {
            if (!el.checkVisibility() || el.closest('.cell_input')) return;
            if (el.scrollWidth > el.clientWidth + 1) {
                const text = what === 'formula' && MathJax.startup.document
                    ? ([...MathJax.startup.document.math].find(m => m.typesetRoot === el) || {}).math || ''
                    : el.textContent;
                out.push(`${what} ${el.scrollWidth}>${el.clientWidth} px: ${text.trim().slice(0, 70)}`);
            }
        };
        document.querySelectorAll('.bd-article mjx-container[display="true"]').forEach(e => check(e, 'formula'));
        document.querySelectorAll('.bd-article .cell_output').forEach(e => check(e, 'output'));
        document.querySelectorAll('.bd-article .pst-scrollable-table-container').forEach(e => check(e, 'table'));
        return out;
    }""")
    assert not wide, f"{name}: {len(wide)} wider than the column at 1280 px: " + "; ".join(wide[:8])


# the pages with SVG figures drawn in the browser: the chapters' live widgets, the new set's figures
SVG_PAGES = CHAPTERS + NEW_SET


@pytest.mark.parametrize("width", ["laptop", "phone"])
@pytest.mark.parametrize("name", pages_for("test_svg_figure_text_legible", SVG_PAGES))
def test_svg_figure_text_legible(at, name, width):
    """Every text of an SVG figure drawn in the page (a live widget's, the new set's) is >= 11 CSS
    px at its displayed size, on a laptop and on a phone, where the figure shrinks to the column:
    its font size times the figure's displayed width over its viewBox width (every answer open)."""
    found = at(width, name, "open").page.evaluate("""() => [...document.querySelectorAll('.bd-article svg.r1-figure')]
        .flatMap(svg => {
            const scale = svg.getBoundingClientRect().width / svg.viewBox.baseVal.width;
            return [...svg.querySelectorAll('text')].map(t => [t.textContent,
                parseFloat(getComputedStyle(t).fontSize) * scale, svg.getAttribute('aria-label').slice(0, 40)]);
        })""")
    assert found, f"{name}: expected SVG figures with text, found none"
    small = [f"{text!r} {px:.1f} px in {label!r}" for text, px, label in found if px < MIN_TEXT_PX]
    assert not small, f"{name} at {width}: {len(small)} SVG labels under {MIN_TEXT_PX} px: " + "; ".join(small[:6])


@pytest.mark.parametrize("name", pages_for("test_visible_code_lines_not_more_than_prose", CHAPTERS))
def test_visible_code_lines_not_more_than_prose(at, name):
    """With every solution open, the code lines shown (not folded) are no more than the prose lines."""
    counts = at("laptop", name, "open").page.evaluate(CODE_AND_PROSE)
    assert counts["code"] <= counts["prose"], \
        f"{name}: {counts['code']} visible code lines, {counts['prose']} prose lines (fold set-up/plot/check code)"


@pytest.mark.parametrize("name", pages_for("test_figure_text_legible", CHAPTERS + PRACTICE))
def test_figure_text_legible(at, book, name):
    """Every text in every figure and animation frame is >= 11 CSS px at its displayed width at 1280.

    Computed, not measured from pixels: each PNG carries, in a tEXt chunk named
    ``robotics1:min-text-pt``, the smallest font size of its texts in points (written by
    robotics1.plotting), and its dpi in the standard pHYs chunk (matplotlib writes it); a text
    of s pt is s/72*dpi image pixels high, shown at displayed/natural width of that.
    """
    shown = at("laptop", name, "open").page.evaluate("""() => [...document.querySelectorAll('.bd-article img')].map(img => ({
        src: img.src, width: img.getBoundingClientRect().width, anim: !!img.closest('.animation'),
        natural: img.naturalWidth}))""")
    problems = []
    anim = iter(animation_frames(book, name))
    for k, img in enumerate(shown):
        frames = next(anim, []) if img["anim"] else [image_bytes(book, name, img["src"])]
        for f, data in enumerate(frames):
            if not data:
                continue
            info = png_info(data)
            px = text_px(info, img["width"])
            where = f"image {k}" + (f" frame {f}" if img["anim"] else "") + f" ({img['src'][-40:]})"
            if px is None:
                problems.append(f"{where}: no {FONT_CHUNK} chunk or no dpi")
                break
            if px < MIN_TEXT_PX:
                problems.append(f"{where}: smallest text {px:.1f} px")
                break
    assert not problems, f"{name}: figure text under {MIN_TEXT_PX} px or unknown: " + "; ".join(problems[:10])
