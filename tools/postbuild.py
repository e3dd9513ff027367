"""Check the built HTML book is self-contained: nothing a page loads comes from the internet.

    .venv/bin/python -m tools.postbuild _build/html

Run by ``./run build`` after Jupyter Book. It changes nothing: the offline
book is obtained by configuration (``_config.yml``: MathJax served from
``_static/mathjax``, no ``sphinx_thebe``), and this step fails the build if a
page still loads a script, stylesheet, image, font or frame from a URL, or if
the build contains a symlink (it would break when the book is copied). A
plain hyperlink (``<a href="https://...">``) is fine: a reader follows it or
not. The browser tests (``tests/browser``) then check every page in Chromium
with the network blocked.
"""

from __future__ import annotations

import pathlib
import re
import sys
from html.parser import HTMLParser

# (tag, attribute) pairs whose URL the browser fetches by itself
FETCHED = {("script", "src"), ("img", "src"), ("iframe", "src"), ("source", "src"),
           ("video", "src"), ("audio", "src"), ("embed", "src"), ("object", "data"),
           ("link", "href")}
LINK_RELS_FETCHED = {"stylesheet", "preload", "modulepreload", "icon", "prefetch"}
REMOTE = re.compile(r"^(?:https?:)?//", re.IGNORECASE)
# a URL that only inline script code would fetch (e.g. a CDN named in a config line)
INLINE_CDN = re.compile(r"https?://(?:[\w.-]*\.)?(?:unpkg\.com|jsdelivr\.net|cdnjs\.cloudflare\.com|"
                        r"googleapis\.com|mybinder\.org|cdn\.plot\.ly|polyfill\.io)[^\s\"'<>]*")


class Fetches(HTMLParser):
    def __init__(self):
        super().__init__(convert_charrefs=True)
        self.remote: list[str] = []
        self._in_script = False

    def handle_starttag(self, tag, attrs):
        attrs = dict(attrs)
        self._in_script = tag == "script" and "src" not in attrs
        for t, a in FETCHED:
            if tag != t or not attrs.get(a):
                continue
            if tag == "link" and not set((attrs.get("rel") or "").split()) & LINK_RELS_FETCHED:
                continue
            if REMOTE.match(attrs[a]):
                self.remote.append(f"<{tag} {a}=\"{attrs[a]}\">")

    def handle_endtag(self, tag):
        if tag == "script":
            self._in_script = False

    def handle_data(self, data):
        if self._in_script:
            self.remote += INLINE_CDN.findall(data)


def check(html_root: pathlib.Path) -> list[str]:
    problems = []
    for page in sorted(html_root.rglob("*.html")):
        if "_static" in page.relative_to(html_root).parts:
            continue   # theme templates shipped as static files, never opened as pages
        parser = Fetches()
        parser.feed(page.read_text(encoding="utf-8", errors="replace"))
        problems += [f"{page.relative_to(html_root)}: loads {url}" for url in parser.remote]
    problems += [f"{p.relative_to(html_root)}: is a symlink" for p in html_root.rglob("*") if p.is_symlink()]
    mathjax = html_root / "_static" / "mathjax" / "es5" / "startup.js"
    if not mathjax.is_file():
        problems.append(f"{mathjax.relative_to(html_root)}: missing (./run build installs MathJax with npm ci)")
    return problems


def main(argv: list[str]) -> int:
    if len(argv) != 1:
        print(__doc__.strip().splitlines()[2].strip(), file=sys.stderr)
        return 2
    html_root = pathlib.Path(argv[0])
    if not (html_root / "index.html").is_file():
        print(f"postbuild: expected a built book in {html_root}, got no index.html", file=sys.stderr)
        return 1
    problems = check(html_root)
    for line in problems:
        print(f"postbuild: {line}", file=sys.stderr)
    if problems:
        print(f"postbuild: the book is not self-contained ({len(problems)} problems)", file=sys.stderr)
        return 1
    pages = sum(1 for p in html_root.rglob("*.html") if "_static" not in p.relative_to(html_root).parts)
    print(f"postbuild: {pages} pages load nothing from the internet")
    return 0


if __name__ == "__main__":
    sys.exit(main(sys.argv[1:]))
