/* The site's math typeset when it is built, not in the reader's browser (grader/site/math.py).
 *
 * Usage: node typeset-math.js MATHJAX_DIR CSS_FILE FONT_URL PAGE.html...
 *
 * MathJax 3 (the vendored copy in MATHJAX_DIR, with its node-main.js) typesets every math
 * element Sphinx wrote into the pages, <span class="math ...">\(TeX\)</span> and
 * <div class="math ...">\[TeX\]</div> (after the equation number), into CommonHTML with its
 * MathML for screen readers, and keeps its TeX in data-tex. The math of the first screens (see
 * IN_PAGE) is typeset in place; further down the element keeps its text and gets the typeset
 * math in a <script type="text/html" class="kinlab-math"> (text the browser neither styles
 * nor lays out: math-fit.js puts it in place when the reader comes near). A display
 * equation that its author spaced apart at \qquad or \quad outside any braces also gets itself
 * broken into lines at those spaces, a second container (class kinlab-lines) after the whole
 * one (kinlab-whole). One stylesheet for all pages goes to CSS_FILE, its fonts under FONT_URL
 * (relative to it): MathJax's, and the rules that fit each display to its box (see fitting()).
 * A page typeset before is typeset again (each run does every page: the stylesheet must hold
 * the characters of all of them). A TeX error (an undefined macro too) fails the run, naming
 * page and equation.
 */
"use strict";
const fs = require("fs");
const path = require("path");

const [mathjaxDir, cssFile, fontURL, ...pages] = process.argv.slice(2);
if (!mathjaxDir || !cssFile || !fontURL) {
  console.error("usage: node typeset-math.js MATHJAX_DIR CSS_FILE FONT_URL PAGE.html...");
  process.exit(2);
}

const MATH = /<(span|div) class="math notranslate nohighlight"([^>]*)>([\s\S]*?)<\/\1>/g;
const EQNO = /<span class="eqno">[\s\S]*?<\/span>/;
const DATA_TEX = /\sdata-tex="([^"]*)"/;
const SCALE = 1.2;  // the text's x-height over MathJax's (what MathJax measures in a browser)
// A display equation is scaled down to fit its box, to no less than this of the text's size
// (half its own size).
const MIN = 0.6;
// The room an equation number takes beside its equation, in the text's em: "(6.12)", its link
// and the theme's gap (pydata-sphinx-theme sets the number right of the equation, in a row).
const NUMBER = 5;
// Math within this many characters of text from the start of the article (about the first
// screen and a half of a phone, the first screen of a laptop; an equation counts as half its
// TeX, a display as two lines) is typeset in the page; the rest waits as text for math-fit.js
// to put in place when the reader comes near.
const IN_PAGE = 1500;
const DISPLAY_CHARACTERS = 100;

function unescapeHtml(text) {
  return text.replace(/&(lt|gt|quot|#39|#x27|amp);/g, (_, e) =>
    ({lt: "<", gt: ">", quot: '"', "#39": "'", "#x27": "'", amp: "&"})[e]);
}

// The length of the text of an HTML fragment, roughly as a reader sees it (tags and spaces
// collapsed).
function textLength(fragment) {
  return fragment.replace(/<script[\s\S]*?<\/script>/g, "").replace(/<[^>]*>/g, "")
    .replace(/\s+/g, " ").length;
}

function escapeText(text) {  // as Sphinx writes TeX into a page
  return text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;");
}

function escapeHtml(text) {
  return text.replace(/&/g, "&amp;").replace(/</g, "&lt;").replace(/>/g, "&gt;")
    .replace(/"/g, "&quot;");
}

// The parts of a TeX display at top-level \qquad / \quad, or null if it has none (or is
// already laid out in rows and columns).
function parts(tex) {
  // Sphinx wraps a display with a line break (in a matrix, say) in split: look inside
  const split = /^\s*\\begin\{split\}([\s\S]*)\\end\{split\}\s*$/.exec(tex);
  if (split && split[1].indexOf("\\begin{split}") < 0) {
    tex = split[1];
  }
  const token = /\\begin\b|\\end\b|\\left\b|\\right\b|\\qquad\b|\\quad\b|\\\\|\\[{}&]|\\[A-Za-z]+|\\.|[{}&]/g;
  let depth = 0, env = 0, start = 0, m;
  const found = [];
  while ((m = token.exec(tex)) !== null) {
    const t = m[0];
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
  const lines = [];
  found.forEach((part) => {
    const bare = part.trim();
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

// The TeX of a math element: Sphinx's text between its delimiters.
function texOf(content, display) {
  const text = unescapeHtml(content.replace(EQNO, "")).trim();
  const [open, close] = display ? ["\\[", "\\]"] : ["\\(", "\\)"];
  if (!text.startsWith(open) || !text.endsWith(close)) {
    throw new Error(`a math element without ${open} ... ${close}: ${text.slice(0, 80)}`);
  }
  return text.slice(open.length, -close.length).trim();
}

// The rules that fit each display equation to its box, for the widths ``halves`` (half em) of
// the site's displays: a display box is a size container; an equation shows whole, or, where
// its box is narrower than it, broken into lines if it has them; the one shown is scaled down
// to its box (to no less than MIN), and scrolls if that is not enough.
function fitting(halves) {
  const rules = [
    "\n/* kinlab: display equations fitted to their box (grader/site/assets/typeset-math.js) */",
    "div.math { container-type: inline-size; }",
    `mjx-container[jax="CHTML"] { font-size: ${SCALE * 100}%; }`,
    "div.math > mjx-container.kinlab-lines { display: none; }",
  ];
  for (const key of [...halves].sort((a, b) => parseInt(a) - parseInt(b) || (a < b ? -1 : 1))) {
    const half = parseInt(key), numbered = key.endsWith("n"), em = half / 2;
    const room = numbered ? `(100cqw - ${NUMBER}em)` : "100cqw";
    const which = `[data-width="${half}"]` + (numbered ? "[data-numbered]" : ":not([data-numbered])");
    rules.push(`mjx-container[display="true"]${which} { font-size: `
      + `clamp(${MIN * 100}%, calc(${room} / ${em}), ${SCALE * 100}%); }`);
    const whole = +(em * SCALE + (numbered ? NUMBER : 0)).toFixed(3);
    rules.push(`@container (max-width: ${whole}em) { `
      + `div.math > mjx-container.kinlab-whole${which}:has(+ .kinlab-lines) { display: none; } `
      + `div.math > mjx-container.kinlab-whole${which} + .kinlab-lines { display: block; } }`);
  }
  return rules.join("\n") + "\n";
}

async function main() {
  const MathJax = await require(path.resolve(mathjaxDir, "node-main.js")).init({
    loader: {load: ["input/tex", "output/chtml", "a11y/assistive-mml"]},
    // an undefined macro is an error, not red text on the page
    tex: {packages: {"[-]": ["noundefined"]}},
    chtml: {fontURL, scale: 1, matchFontHeight: false},  // the scale is in the stylesheet
    startup: {typeset: false},
  });
  const adaptor = MathJax.startup.adaptor;
  const doc = MathJax.startup.document;
  const errors = [];
  // The width of a TeX display in MathJax's em (once typeset: its extensions are loaded).
  function width(tex) {
    const item = new doc.options.MathItem(tex, doc.inputJax[0], true);
    item.setMetrics(16, 8, 1e6, 1e6, 1);
    item.convert(doc);
    return doc.outputJax.getBBox(item, doc).w;
  }
  const widths = new Set();  // of the displays, in half em rounded up, "n" if numbered
  async function typeset(tex, display, where, kind, numbered) {
    const node = await MathJax.tex2chtmlPromise(tex, {display});
    adaptor.setAttribute(node, "tabindex", "0");  // as MathJax's menu does: a key opens it
    if (display) {
      const half = Math.ceil(width(tex) * 2);
      widths.add(numbered ? `${half}n` : `${half}`);
      adaptor.addClass(node, `kinlab-${kind}`);
      adaptor.setAttribute(node, "data-width", String(half));
      if (numbered) {
        adaptor.setAttribute(node, "data-numbered", "");
      }
    }
    const html = adaptor.outerHTML(node);
    if (html.includes("<mjx-merror")) {
      const message = (/data-mjx-error="([^"]*)"/.exec(html) || [])[1]
        || adaptor.textContent(node);
      errors.push(`${where}: TeX error in ${JSON.stringify(tex.slice(0, 120))}: ${message}`);
    }
    return html;
  }

  const site = path.dirname(path.dirname(path.resolve(cssFile)));  // CSS_FILE is in _static/
  let count = 0;
  for (const page of pages) {
    const text = fs.readFileSync(page, "utf8");
    const found = [...text.matchAll(MATH)];
    if (!found.length) {
      continue;
    }
    const out = [];
    let last = 0;
    let read = -Infinity;  // characters of text before the math element, from the article on
    for (const m of found) {
      const [whole, tag, attrs, content] = m;
      const before = text.slice(last, m.index);
      const article = before.lastIndexOf("<article");
      read = article >= 0 ? textLength(before.slice(article)) : read + textLength(before);
      const display = tag === "div";
      const where = path.relative(site, page);  // book/<chapter>/<page>.html
      const kept = DATA_TEX.exec(attrs);
      const tex = kept ? unescapeHtml(kept[1]) : texOf(content, display);  // typeset before, or not
      const eqno = display ? (EQNO.exec(content) || [""])[0] : "";
      const chtml = await typeset(tex, display, where, "whole", !!eqno);
      const broken = display && parts(tex);
      const lines = broken ? await typeset("\\begin{gathered}" + broken.join(" \\\\ ")
        + "\\end{gathered}", true, where, "lines", !!eqno) : "";
      // the first screens' math typeset in the page, the rest as text to put in place later
      const inPage = read < IN_PAGE;
      const sphinx = (display ? "\n" + eqno + "\\[" : "\\(") + escapeText(tex)
        + (display ? "\\]" : "\\)");
      out.push(before,
        `<${tag} class="math notranslate nohighlight"${attrs.replace(DATA_TEX, "")}`,
        ` data-tex="${escapeHtml(tex)}">`,
        inPage ? (display ? "\n" + eqno : "") + chtml + lines
          : `${sphinx}<script type="text/html" class="kinlab-math">${chtml}${lines}</script>`,
        `</${tag}>`);
      last = m.index + whole.length;
      read += display ? DISPLAY_CHARACTERS : tex.length / 2;
      count++;
    }
    out.push(text.slice(last));
    fs.writeFileSync(page, out.join(""));
  }
  if (errors.length) {
    console.error(errors.join("\n"));
    process.exit(1);
  }
  fs.writeFileSync(cssFile, adaptor.textContent(MathJax.chtmlStylesheet()) + fitting(widths));
  console.log(JSON.stringify({pages: pages.length, math: count}));
}

main().catch((err) => {
  console.error(err && err.stack || String(err));
  process.exit(1);
});
