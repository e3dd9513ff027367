/* The book's own script (loaded on every page, after the theme's).

   A box that scrolls sideways inside the page (a wide display formula, a
   code cell, an output or a table wider than the column: _static/book.css)
   must be reachable from the keyboard, or keyboard users cannot scroll it
   (WCAG 2.1.1; axe-core rule "scrollable-region-focusable"). Each such box
   that actually overflows gets tabindex="0" and a label saying what it is;
   checked again after MathJax has typeset the page, whenever it typesets more
   (it typesets lazily: a formula when it nears the screen, so those of a
   solution when the reader opens it) and when the window is resized (a box
   that no longer overflows is taken out of the tab order). */
(function () {
  "use strict";
  var SELECTOR = [
    ".bd-article mjx-container",
    ".bd-article .cell_input pre", ".bd-article div.highlight pre",
    ".bd-article .cell_output", ".bd-article .cell_output .output",
    ".bd-article .pst-scrollable-table-container",
  ].join(", ");

  function label(el) {
    if (el.matches("mjx-container")) return "formula, scrolls sideways";
    if (el.closest(".cell_input")) return "code, scrolls sideways";
    if (el.closest(".cell_output")) return "output, scrolls sideways";
    return "table, scrolls sideways";
  }

  function mark() {
    document.querySelectorAll(SELECTOR).forEach(function (el) {
      var overflows = el.scrollWidth > el.clientWidth;   // as axe-core counts it
      // not "no tabindex yet": the theme (pydata-sphinx-theme) sets tabIndex -1 on a box that
      // does not overflow, and again 300 ms after a resize or a change of the page: a box that
      // came to overflow when its solution opened kept the theme's -1 until then
      if (overflows && !el.hasAttribute("data-book-scroll")) {
        el.setAttribute("tabindex", "0");
        el.setAttribute("data-book-scroll", "");
        if (!el.matches("mjx-container")) {
          el.setAttribute("role", "region");
          el.setAttribute("aria-label", label(el));
        }
      } else if (!overflows && el.hasAttribute("data-book-scroll")) {
        el.removeAttribute("tabindex");
        el.removeAttribute("data-book-scroll");
        if (!el.matches("mjx-container")) {
          el.removeAttribute("role");
          el.removeAttribute("aria-label");
        }
      }
    });
    document.documentElement.setAttribute("data-book-scroll-checked", "");
  }

  var timer = null;
  function later() { clearTimeout(timer); timer = setTimeout(mark, 150); }

  function start() {
    mark();
    var mj = window.MathJax;
    if (mj && mj.startup && mj.startup.promise) {
      mj.startup.promise.then(mark);
    } else {
      window.addEventListener("load", mark);
    }
    window.addEventListener("resize", later);
    var article = document.querySelector(".bd-article");
    if (article && window.MutationObserver) {
      new MutationObserver(function (changes) {
        for (var i = 0; i < changes.length; i++) {
          for (var j = 0; j < changes[i].addedNodes.length; j++) {
            var node = changes[i].addedNodes[j];
            if (node.nodeName === "MJX-MATH" || (node.querySelector && node.querySelector("mjx-math"))) {
              document.documentElement.removeAttribute("data-book-scroll-checked");
              later();
              return;
            }
          }
        }
      }).observe(article, {childList: true, subtree: true});
    }
  }

  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
})();

/* The solutions' toggles, named by what they show (WCAG 2.5.3, label in name).
   sphinx-togglebutton's button in a solution's title shows "Click to show" /
   "Click to hide" (its data-toggle-hint, drawn by CSS ::before at 768 px and
   wider) but is named aria-label="Toggle hidden content", which does not
   contain that text (axe-core cannot see text drawn by CSS, so it reports
   nothing). Each such button is named by its hint followed by the title it
   sits in ("Click to show Solution"), renamed whenever togglebutton changes
   the hint; aria-expanded, set by togglebutton, still tells the state. */
(function () {
  "use strict";
  function name(button) {
    var hint = button.getAttribute("data-toggle-hint");
    if (!hint) return;
    var title = button.closest(".admonition-title");
    var words = title ? title.textContent.replace(/\s+/g, " ").trim() : "";
    var label = words ? hint + " " + words : hint;
    if (button.getAttribute("aria-label") !== label) button.setAttribute("aria-label", label);
  }
  function start() {
    document.querySelectorAll("button.toggle-button[data-toggle-hint]").forEach(name);
    if (window.MutationObserver) {
      new MutationObserver(function (changes) {
        changes.forEach(function (c) { if (c.target.matches("button.toggle-button")) name(c.target); });
      }).observe(document.body, {attributes: true, attributeFilter: ["data-toggle-hint"], subtree: true});
    }
  }
  // after sphinx-togglebutton, whose script comes first and adds its buttons on DOMContentLoaded
  if (document.readyState === "loading") {
    document.addEventListener("DOMContentLoaded", start);
  } else {
    start();
  }
})();
