/* The book on paper: before printing (Ctrl+P, or ./run pdf, which calls
 * robotics1PreparePrint() itself), open every solution, replace each
 * animation by a strip of a few key frames (first, a third, two thirds,
 * last), shrink a displayed formula that is wider than the page, and mark
 * what is taller than a third of a page (.print-long: it may break between its
 * lines, print.css). After printing the page is as it was (solutions closed
 * again). See print.css. */
(function () {
  "use strict";

  var opened = [];
  var KEY_FRAMES = 4;
  // the height of print.css's A4 page box (297 mm less the 14 + 17 mm margins) in CSS px
  var PAGE_CSS_PX = (297 - 14 - 17) / 25.4 * 96;
  // kept whole on paper (print.css and the theme), unless taller than a third of a page: a
  // block that tall, pushed to the next page, would leave as large a gap behind it (and one
  // taller than a page breaks anyway). A result box, a figure, a formula stay whole always.
  var WHOLE = ".bd-article div.highlight, .bd-article div[class*='highlight-'], .bd-article .cell_output pre, " +
              ".bd-article table, .bd-article .admonition.exercise";

  function strips() {
    var players = document.querySelectorAll(".animation");
    for (var i = 0; i < players.length; i++) {
      var anim = players[i];
      if (anim.nextElementSibling && anim.nextElementSibling.classList.contains("print-strip")) { continue; }
      var img = anim.querySelector("img[id^='_anim_img']");
      var player = img && window["anim" + img.id.slice("_anim_img".length)];
      if (!player || !player.frames || !player.frames.length) { continue; }
      var n = player.frames.length, picks = [];
      var alt = img.getAttribute("alt") || "";   // what the animation shows: said once, by the first frame
      for (var k = 0; k < KEY_FRAMES; k++) {
        var f = Math.round(k * (n - 1) / (KEY_FRAMES - 1));
        if (picks.indexOf(f) < 0) { picks.push(f); }
      }
      var strip = document.createElement("div");
      strip.className = "print-strip";
      picks.forEach(function (f) {
        var fig = document.createElement("figure");
        var frame = document.createElement("img");
        frame.src = player.frames[f].src;
        frame.alt = (f === picks[0] && alt ? alt + " (" : "") + "frame " + (f + 1) + " of " + n +
                    (f === picks[0] && alt ? ")" : "");
        var cap = document.createElement("figcaption");
        cap.textContent = "frame " + (f + 1) + " of " + n;
        fig.appendChild(frame);
        fig.appendChild(cap);
        strip.appendChild(fig);
      });
      anim.parentNode.insertBefore(strip, anim.nextSibling);
    }
  }

  function openSolutions() {
    var closed = document.querySelectorAll(".admonition.toggle-hidden");
    for (var i = 0; i < closed.length; i++) {
      closed[i].classList.remove("toggle-hidden");
      opened.push(closed[i]);
    }
  }

  function fitFormulas() {
    var shown = document.querySelectorAll("mjx-container[display='true']");
    for (var i = 0; i < shown.length; i++) {
      var m = shown[i], room = m.parentNode.clientWidth, need = m.scrollWidth;
      m.style.zoom = "";
      if (room > 0 && need > room) { m.style.zoom = String(Math.floor(100 * room / need) / 100); }
    }
  }

  function markLong() {
    var blocks = document.querySelectorAll(WHOLE);
    for (var i = 0; i < blocks.length; i++) {
      var h = blocks[i].getBoundingClientRect().height;
      blocks[i].classList.toggle("print-long", h > PAGE_CSS_PX / 3);
    }
  }

  function fitted() { fitFormulas(); markLong(); }

  /* MathJax typesets lazily (a formula when it nears the screen): once the
     solutions are open, every formula left is typeset, then fitted (and the long
     blocks marked, now that their heights are final). Returns a
     promise (./run pdf waits for it; on Ctrl+P, MathJax's own "beforeprint"
     handler, which runs after this one, typesets what is left). */
  function prepare() {
    strips();
    openSolutions();
    fitted();
    var doc = window.MathJax && MathJax.startup && MathJax.startup.document;
    if (doc && doc.lazyTypesetAll) { return doc.lazyTypesetAll().then(fitted); }
    return Promise.resolve();
  }

  function restore() {
    opened.forEach(function (el) { el.classList.add("toggle-hidden"); });
    opened = [];
  }

  window.robotics1PreparePrint = prepare;
  window.addEventListener("beforeprint", prepare);
  window.addEventListener("afterprint", restore);
})();
