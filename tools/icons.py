"""Make the book's icon font: the theme's Font Awesome (solid) cut down to the icons the pages use.

    .venv/bin/python -m tools.icons [HTML_ROOT]      # after ./run build; rewrites _static/icons/

The theme ships the whole Font Awesome 6 solid font (fa-solid-900.woff2, 156 kB,
about 1400 icons) and every page that shows an icon loads it. The book uses
about twenty: the theme's buttons (<i class="fa-solid fa-bars"> ...), the
icons its stylesheets put in ::before/::after (admonitions, breadcrumbs, the
page contents' caret) and those of _static/players.css (the animation
players) and _static/book.css (the result box). This script finds them in the
built book and writes _static/icons/fa-solid-book.woff with only those glyphs;
_static/book.css declares it under the theme's own font name, after the
theme's declaration, so the browser uses it and never loads the full font.

Run it again when a page starts using another icon; the browser test
test_icons_in_the_subset fails until then (an icon missing from the subset
would show as an empty box).
"""

from __future__ import annotations

import pathlib
import re
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
OUT = ROOT / "_static" / "icons" / "fa-solid-book.woff"
PUA = re.compile("[\ue000-\uf8ff]")
ESCAPE = re.compile(r"\\([0-9a-fA-F]{4,6})\s?")
RULE = re.compile(r"([^{}]+)\{([^{}]*)\}")
FA_SELECTOR = re.compile(r"\s*\.fa-([a-z0-9-]+)(?:::?before)?\s*")
ICON = re.compile(r"(?:--fa|content)\s*:\s*\"(.)\"")


def unescape(css: str) -> str:
    return ESCAPE.sub(lambda m: chr(int(m.group(1), 16)), css)


def used_codepoints(html_root: pathlib.Path) -> set[int]:
    """The Font Awesome codepoints the built book can show."""
    css_files = sorted((html_root / "_static").rglob("*.css"))
    css_files = [p for p in css_files if "mathjax" not in p.parts and "icons" not in p.parts]
    by_class: dict[str, str] = {}
    other: set[str] = set()
    for path in css_files:
        css = unescape(path.read_text(encoding="utf-8", errors="replace"))
        for selectors, body in RULE.findall(css):
            names = [FA_SELECTOR.fullmatch(sel) for sel in selectors.split(",")]
            icon = ICON.search(body)
            if icon and all(names):        # .fa-bars, .fa-navicon { --fa: "\f0c9" }
                for m in names:
                    by_class.setdefault(m.group(1), icon.group(1))
            else:                          # icons of other rules (admonitions, carets, players, results)
                other |= set(PUA.findall(body))
    classes: set[str] = set()
    for page in html_root.rglob("*.html"):
        if "_static" in page.relative_to(html_root).parts:
            continue
        classes |= set(re.findall(r"\bfa-([a-z0-9-]+)", page.read_text(encoding="utf-8", errors="replace")))
    chars = {by_class[c] for c in classes if c in by_class} | other
    return {ord(c) for c in chars}


def main(argv: list[str]) -> int:
    from fontTools import subset

    html_root = pathlib.Path(argv[0] if argv else ROOT / "_build" / "html")
    source = html_root / "_static" / "vendor" / "fontawesome" / "webfonts" / "fa-solid-900.ttf"
    if not source.is_file():
        print(f"icons: expected the theme's font {source} (./run build first)", file=sys.stderr)
        return 1
    codepoints = used_codepoints(html_root)
    options = subset.Options()
    options.flavor = "woff"          # zlib (woff2 would need brotli, which is not pinned)
    options.layout_features = []
    options.name_IDs = ["*"]          # keep the licence and names (SIL OFL 1.1)
    options.notdef_outline = True
    font = subset.load_font(str(source), options)
    subsetter = subset.Subsetter(options)
    subsetter.populate(unicodes=sorted(codepoints))
    subsetter.subset(font)
    OUT.parent.mkdir(parents=True, exist_ok=True)
    subset.save_font(font, str(OUT), options)
    listed = " ".join(f"{c:04x}" for c in sorted(codepoints))
    print(f"icons: {OUT.relative_to(ROOT)}: {len(codepoints)} icons, {OUT.stat().st_size} bytes ({listed})")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
