/* Fit display equations to their box on narrow screens (MathJax 3 does not break lines).
 *
 * After MathJax has typeset the page (and on resize), a display equation wider than its box is
 * first broken into lines where its author spaced its parts apart: at \qquad or \quad outside
 * any braces or environment ("A, \qquad B" becomes A above B, "A \quad\Rightarrow\quad B" puts
 * "⇒ B" on the second line). Still too wide, it is scaled down to fit, to no less than MIN of its
 * size; one that would need more keeps its size and scrolls (break it in the source). Deferred
 * after MathJax; on a page without math it does nothing.
 */
(function () {
  "use strict";
  var MIN = 0.6;
  var mj = window.MathJax;
  if (!mj || !mj.startup || !mj.startup.promise) {
    return;
  }

  // The parts of a TeX display at top-level \qquad / \quad, or null if it has none (or is
  // already laid out in rows and columns).
  function parts(tex) {
    // Sphinx wraps a display with a line break (in a matrix, say) in split: look inside
    var split = /^\s*\\begin\{split\}([\s\S]*)\\end\{split\}\s*$/.exec(tex);
    if (split && split[1].indexOf("\\begin{split}") < 0) {
      tex = split[1];
    }
    var token = /\\begin\b|\\end\b|\\left\b|\\right\b|\\qquad\b|\\quad\b|\\\\|\\[{}&]|\\[A-Za-z]+|\\.|[{}&]/g;
    var depth = 0, env = 0, start = 0, found = [], m;
    while ((m = token.exec(tex)) !== null) {
      var t = m[0];
      if (t === "{" || t === "\\left") { depth++; }
      else if (t === "}" || t === "\\right") { depth--; }
      else if (t === "\\begin") { env++; }
      else if (t === "\\end") { env--; }
      else if ((t === "\\\\" || t === "&") && depth === 0 && env === 0) { return null; }
      else if ((t === "\\qquad" || t === "\\quad") && depth === 0 && env === 0) {
        found.push(tex.slice(start, m.index));
        start = m.index + t.length;
      }
    }
    found.push(tex.slice(start));
    var lines = [];
    found.forEach(function (part) {
      var bare = part.trim();
      if (!bare) { return; }
      // a lone connective (\Rightarrow, \iff, =) starts the next line instead of its own
      if (lines.length && /^(\\[A-Za-z]+|[=<>])$/.test(lines[lines.length - 1].trim())) {
        lines[lines.length - 1] += " " + bare;
      } else {
        lines.push(bare);
      }
    });
    return lines.length > 1 ? lines : null;
  }

  var records = [];  // {tex, whole (container as typeset), split (broken into lines) or null}

  function tooWide(node) {
    return node.clientWidth > 0 && node.scrollWidth > node.clientWidth + 1;
  }

  function show(record, node) {
    var shown = record.shown || record.whole;
    if (shown !== node) {
      shown.replaceWith(node);
      record.shown = node;
    }
  }

  function breakLines() {
    var added = false;
    records.forEach(function (record) {
      show(record, record.whole);
      record.whole.style.fontSize = "";
      record.whole.classList.remove("kinlab-fitted");
    });
    var wide = records.filter(function (record) { return tooWide(record.whole); });
    wide.forEach(function (record) {
      if (record.split === undefined) {
        var lines = parts(record.tex);
        record.split = lines && mj.tex2chtml(
          "\\begin{gathered}" + lines.join(" \\\\ ") + "\\end{gathered}", {display: true});
        if (record.split && record.split.querySelector("mjx-merror")) {
          record.split = null;  // a TeX error: keep the equation whole
        }
        added = added || !!record.split;
      }
      if (record.split) {
        show(record, record.split);
      }
    });
    if (added) {  // the stylesheet gets the characters of the new lines
      mj.startup.document.clear();
      mj.startup.document.updateDocument();
    }
  }

  // Reads, then writes, then reads: one layout per pass, not one per equation.
  function scale() {
    var eqs = Array.prototype.slice.call(
      document.querySelectorAll('mjx-container[display="true"]'));
    eqs.forEach(function (eq) {
      if (eq.style.fontSize) {
        eq.style.fontSize = "";
        eq.classList.remove("kinlab-fitted");
      }
    });
    var scales = eqs.map(function (eq) {
      var box = eq.clientWidth, wide = eq.scrollWidth;
      return box > 0 && wide > box + 1 ? Math.max(MIN, Math.floor(box / wide * 100) / 100) : 1;
    });
    eqs.forEach(function (eq, i) {
      if (scales[i] < 1) {
        eq.style.fontSize = Math.round(scales[i] * 100) + "%";
      }
    });
    eqs.forEach(function (eq, i) {
      if (scales[i] < 1 && eq.scrollWidth <= eq.clientWidth + 1) {
        eq.classList.add("kinlab-fitted");
      }
    });
  }

  // Each step in a task of its own (short tasks keep the page responsive); when done the page
  // says so: <html data-math-fit="done">.
  function fit() {
    setTimeout(function () {
      breakLines();
      setTimeout(function () {
        scale();
        document.documentElement.dataset.mathFit = "done";
      }, 0);
    }, 0);
  }

  var timer = null;
  mj.startup.promise.then(function () {
    var doc = mj.startup.document;
    document.documentElement.dataset.mathFit = "pending";
    records = Array.from(doc.math || []).filter(function (item) {
      return item.display && item.typesetRoot && typeof item.math === "string";
    }).map(function (item) {
      return {tex: item.math, whole: item.typesetRoot};
    });
    fit();
    window.addEventListener("resize", function () {
      clearTimeout(timer);
      timer = setTimeout(function () {
        document.documentElement.dataset.mathFit = "pending";
        fit();
      }, 150);
    });
  });
})();
