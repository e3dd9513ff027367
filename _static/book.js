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
      if (overflows && !el.hasAttribute("tabindex")) {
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
