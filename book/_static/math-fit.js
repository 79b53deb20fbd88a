/* The site's math near the view put in place; MathJax's menu when a reader asks for it.
 *
 * The math is typeset when the site is built (grader/site/math.py): that of the first screens
 * in the page; further down each math element keeps its TeX and carries its typeset math as
 * text (<script type="text/html" class="kinlab-math">), which the browser neither styles nor
 * lays out. This script puts that in place of the TeX: at once for the math in the view, then
 * for the math within a screen of it, then, once the reader scrolls, for the math that comes
 * within a screen of the view (an IntersectionObserver), CHUNK elements per task; all of it
 * before printing.
 * No MathJax runs for that, and nothing is measured: the build's stylesheet fits each display
 * equation to its box (broken into lines, or scaled down). While math waits the page says
 * <html data-math-fit="pending">, then "done".
 *
 * MathJax itself (data-mathjax on this script's tag: its path next to this script) loads when a
 * reader opens the context menu on an equation (a right click, a long press, the context-menu
 * key on a focused one): that equation is typeset again by MathJax from its TeX (data-tex) and
 * MathJax's menu opens on it (zoom, the TeX to copy, the accessibility explorer with speech).
 * Other scripts get MathJax from window.kinlabMathJax(), a promise (mathjax2-bridge.js, for
 * widget labels).
 */
(function () {
  "use strict";
  var CHUNK = 4;  // math elements put in place per task, but for those in the view
  var me = document.currentScript;
  var source = me && me.dataset.mathjax;  // MathJax's path in _static, next to this script
  var root = document.documentElement;

  function removeTeX(element) {
    Array.prototype.slice.call(element.childNodes).forEach(function (node) {
      if (node.nodeType === Node.TEXT_NODE) {
        node.remove();
      }
    });
  }

  function waiting(element) {
    return !!element.querySelector(":scope > script.kinlab-math");
  }

  // The typeset math of math elements in place of their TeX.
  function place(elements) {
    elements.forEach(function (element) {
      var script = element.querySelector(":scope > script.kinlab-math");
      if (!script) {
        return;  // in place already
      }
      var holder = document.createElement("template");
      holder.innerHTML = script.textContent;
      removeTeX(element);
      script.replaceWith(holder.content);
    });
  }

  var pending = 0;
  function later(elements) {  // CHUNK per task, the page "pending" meanwhile
    pending++;
    root.dataset.mathFit = "pending";
    (function next() {
      place(elements.splice(0, CHUNK));
      if (elements.length) {
        setTimeout(next, 0);
      } else if (--pending === 0) {
        root.dataset.mathFit = "done";
      }
    })();
  }

  var math = Array.prototype.slice.call(document.querySelectorAll(".math")).filter(waiting);
  var h = window.innerHeight, view = [], near = [], rest = [];
  math.forEach(function (e) {
    var box = e.getBoundingClientRect();
    (box.bottom > 0 && box.top < h ? view
      : box.bottom > -h && box.top < 2 * h ? near : rest).push(e);
  });
  place(view);
  root.dataset.mathFit = "done";
  if (near.length) {
    later(near);
  }

  // the rest when it comes within a screen of the view, not before the reader moves
  var observer = new IntersectionObserver(function (entries) {
    var due = entries.filter(function (entry) { return entry.isIntersecting; })
      .map(function (entry) { observer.unobserve(entry.target); return entry.target; });
    if (due.length) {
      later(due);
    }
  }, {rootMargin: "100% 0px"});
  window.addEventListener("scroll", function () {
    rest.forEach(function (e) { observer.observe(e); });
  }, {once: true, passive: true});
  window.addEventListener("beforeprint", function () {
    observer.disconnect();
    place(math);
  });

  // --- MathJax, when a reader asks for its menu ---------------------------------------------
  var config = window.MathJax;  // the page's MathJax configuration (Sphinx's mathjax3_config)
  if (!source || !config || config.version) {
    return;
  }
  config.startup = config.startup || {};
  config.startup.typeset = false;  // the page is typeset already
  // as built: the stylesheet scales the math (and fits the displays)
  config.chtml = Object.assign({scale: 1, matchFontHeight: false}, config.chtml);
  var loaded = null;
  window.kinlabMathJax = function () {
    loaded = loaded || new Promise(function (resolve, reject) {
      var script = document.createElement("script");
      script.src = new URL(source, me.src).href;
      script.onload = function () {
        window.MathJax.startup.promise.then(function () { resolve(window.MathJax); }, reject);
      };
      script.onerror = function () { reject(new Error("MathJax did not load: " + script.src)); };
      document.head.appendChild(script);
    });
    return loaded;
  };

  // A math element typeset again by MathJax from its TeX (its menu attached, its box fitted as
  // the build's was); resolves to its new container.
  function live(element) {
    return window.kinlabMathJax().then(function (mj) {
      place([element]);
      var built = element.querySelector(":scope > mjx-container:not(.kinlab-lines)");
      var width = built && built.dataset.width;
      var isDisplay = element.tagName === "DIV";
      var tex = element.dataset.tex;
      var text = document.createTextNode(isDisplay ? "\\[" + tex + "\\]" : "\\(" + tex + "\\)");
      built.replaceWith(text);
      element.dataset.live = "mathjax";
      return mj.typesetPromise([element]).then(function () {
        var container = element.querySelector(":scope > mjx-container:not(.kinlab-lines)");
        if (isDisplay) {
          container.classList.add("kinlab-whole");
          container.dataset.width = width;
        }
        return container;
      });
    });
  }

  document.addEventListener("contextmenu", function (event) {
    var element = event.target.closest && event.target.closest(".math[data-tex]");
    if (!element || element.dataset.live) {
      return;  // not math, or MathJax's own: its menu opens
    }
    event.preventDefault();
    live(element).then(function (container) {
      container.dispatchEvent(new MouseEvent("contextmenu", {
        bubbles: true, cancelable: true, clientX: event.clientX, clientY: event.clientY,
        screenX: event.screenX, screenY: event.screenY}));
    }).catch(function (err) { console.warn("math-fit:", err); });
  });
})();
