"""The class report: per question how many students got it, and the named mistakes ranked by how
many students made them, so a lecturer sees what to explain again (instructor-only output).

A *named mistake* of a question is one of its catalogued mistakes
(:attr:`grader.bank.question.Question.mistakes`) whose value
the result is (:func:`kinlab.checks.named_mistakes`) in the most failing cases of the question
(so a case where two mistakes give the same value, as at theta = 0, does not count both),
shown by its name (e.g. ``transpose``); or the cause the judge diagnosed (``Verdict.cause`` of
:func:`kinlab.checks.judge`: a catalogued mistake, or a relation such as ``the result is the
negative of ...``). Hidden
cases count too (the report shows no inputs, only the names). Each submission's journal entry
keeps its own ``{question: {label: cause}}`` (:func:`mistakes_of`), so a rerun that grades
nothing still writes the full report; a student counts once per question and mistake. The report
is aggregated: it holds counts, never a submission's name or text.

>>> entries = [{"status": "graded", "scores": {"rotz": 2.0}, "possible_q": {"rotz": 2.0},
...             "mistakes": {}},
...            {"status": "graded", "scores": {"rotz": 0.0}, "possible_q": {"rotz": 2.0},
...             "mistakes": {"rotz": {"transpose": "transpose: rows and columns swapped"}}}]
>>> tally(["rotz"], entries)["rotz"]
{'full': 1, 'some': 0, 'none': 1, 'unnamed': 0, 'mistakes': [('transpose', 1, 'rows and columns swapped')]}
"""

from kinlab.checks import counted, named_mistakes

from .reports import _scored, one_line

FULL, SOME, NONE, MISTAKE = "#0072B2", "#56B4E9", "#E69F00", "#D55E00"
"""Okabe-Ito colours (safe for colour-blind readers; full/some/none also differ in lightness)."""
GREY = "#999999"
UNNAMED = "lost points, no named mistake"


def label_of(cause, names):
    """``(label, text)`` of one judge's cause: a catalogued mistake ``"name: hint"`` (several
    joined by `` or ``) becomes ``(name, hint)``; a diagnosed relation is its own label.

    >>> label_of("transpose: rows and columns swapped", {"transpose", "degrees"})
    ('transpose', 'rows and columns swapped')
    >>> label_of("the result is 2 times the expected value", {"transpose"})
    ('the result is 2 times the expected value', '')
    """
    head, sep, rest = cause.partition(": ")
    if sep and head and set(head.split(" or ")) <= set(names):
        return head, rest
    return cause, ""


def mistakes_of(outcomes):
    """``{question: {label: cause}}`` of the failing cases in ``outcomes`` (the third value of
    :func:`grader.grade.scoring.score`); questions without a named mistake are left out."""
    out = {}
    for q, groups in outcomes.items():
        found = {}
        failed = [f for group in groups for f in group.failed]
        matched, hints = {}, {}  # per catalogued mistake: how many failing cases it matches
        for case, got, _ in failed:
            for m in named_mistakes(case, got):
                matched[m["name"]] = matched.get(m["name"], 0) + 1
                hints.setdefault(m["name"], m["hint"])
        for label in sorted(m for m, k in matched.items() if k == max(matched.values())):
            found[one_line(label, 200)] = one_line(f"{label}: {hints[label]}", 400)
        for case, _got, verdict in failed:
            if verdict.cause:
                label, _ = label_of(verdict.cause, [m["name"] for m in case.get("mistakes", ())])
                found.setdefault(one_line(label, 200), one_line(verdict.cause, 400))
        if found:
            out[q] = dict(sorted(found.items()))
    return out


def tally(questions, entries):
    """Per question: how many scored submissions got ``full`` marks, ``some``, ``none``; how many
    lost points with no named mistake (``unnamed``: not written, an exception, a value no cause
    explains); and the named ``mistakes`` as ``(label, students, hint)``, most frequent first
    (ties by label)."""
    graded = _scored(entries)
    out = {}
    for q in questions:
        got = [(float(e["scores"].get(q, 0.0)), float(e["possible_q"].get(q, 0.0))) for e in graded]
        counts, hints = {}, {}
        for e in graded:
            for label, cause in e.get("mistakes", {}).get(q, {}).items():
                counts[label] = counts.get(label, 0) + 1
                hints.setdefault(
                    label, cause[len(label) + 2 :] if cause.startswith(label + ": ") else ""
                )
        ranked = sorted(counts.items(), key=lambda kv: (-kv[1], kv[0]))
        full = sum(s >= p > 0 for s, p in got)
        none = sum(s == 0 for s, _ in got)
        unnamed = sum(
            float(e["scores"].get(q, 0.0)) < float(e["possible_q"].get(q, 0.0))
            and not e.get("mistakes", {}).get(q)
            for e in graded
        )
        out[q] = {
            "full": full,
            "some": len(got) - full - none,
            "none": none,
            "unnamed": unnamed,
            "mistakes": [(label, n, hints[label]) for label, n in ranked],
        }
    return out


def _cut(text, limit):
    return text if len(text) <= limit else text[: limit - 3] + "..."


def report_text(questions, entries, top=None):
    """The class report as plain text (the second part of ``summary.txt``)."""
    counts = tally(questions, entries)
    n = len(_scored(entries))
    width = max([len("question"), *map(len, questions)])
    lines = [
        f"class report: {counted(n, 'scored submission')}",
        "",
        f"{'question'.ljust(width)}  {'full':>5}  {'some':>5}  {'none':>5}  {UNNAMED:>29}",
    ]
    lines += [
        f"{q.ljust(width)}  {c['full']:>5}  {c['some']:>5}  {c['none']:>5}  {c['unnamed']:>29}"
        for q, c in counts.items()
    ]
    lines += [
        "",
        "named mistakes, by how many students made them (once per student, question and mistake):",
        "",
        f"{'question'.ljust(width)}  {'students':>8}  mistake",
    ]
    rows = sorted(
        ((q, *m) for q, c in counts.items() for m in c["mistakes"][:top]),
        key=lambda r: (-r[2], list(questions).index(r[0]), r[1]),
    )
    lines += [
        f"{q.ljust(width)}  {k:>8}  " + _cut(f"{label}: {hint}" if hint else label, 110)
        for q, label, k, hint in rows
    ]
    if not rows:
        lines.append("(none: no failing case had a named cause)")
    return "\n".join(lines) + "\n"


def report_figure(path, name, questions, entries, top=4):
    """The class report as a PNG: who got each question (full / some / none, stacked bars) and
    the ``top`` named mistakes of each question, bars as long as the number of students."""
    import matplotlib

    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    from matplotlib.ticker import MaxNLocator

    counts = tally(questions, entries)
    n = len(_scored(entries))
    qs = list(questions)
    rows = [
        row
        for q in qs
        for row in [(q, label, k, MISTAKE) for label, k, _ in counts[q]["mistakes"][:top]]
        + [(q, UNNAMED, counts[q]["unnamed"], GREY)] * bool(counts[q]["unnamed"])
    ]
    fig, (ax1, ax2) = plt.subplots(
        2,
        1,
        figsize=(9, 1.2 + 0.32 * len(qs) + 0.3 * max(1, len(rows)) + 1.2),
        gridspec_kw={"height_ratios": [max(1.5, 0.32 * len(qs)), max(1, 0.3 * len(rows))]},
    )
    y = range(len(qs))
    left = [0] * len(qs)
    for key, colour, words in (
        ("full", FULL, "full marks"),
        ("some", SOME, "some points"),
        ("none", NONE, "no points"),
    ):
        vals = [counts[q][key] for q in qs]
        bars = ax1.barh(y, vals, left=left, color=colour, label=words, edgecolor="white")
        ax1.bar_label(
            bars,
            labels=[str(v) if v else "" for v in vals],
            label_type="center",
            fontsize=8,
            color="white" if key == "full" else "black",
        )
        left = [a + b for a, b in zip(left, vals)]
    ax1.set_yticks(list(y), qs, fontsize=9)
    ax1.invert_yaxis()
    ax1.set_xlim(0, max(1, n))
    ax1.xaxis.set_major_locator(MaxNLocator(integer=True))
    ax1.set_xlabel("students", fontsize=9)
    ax1.legend(ncol=3, fontsize=8, loc="lower center", bbox_to_anchor=(0.5, 1.0), frameon=False)
    ax1.set_title(
        f"{name}: who got each question ({counted(n, 'scored submission')})", fontsize=10, pad=22
    )
    if rows:
        bars = ax2.barh(range(len(rows)), [r[2] for r in rows], color=[r[3] for r in rows])
        ax2.bar_label(bars, fontsize=8, padding=2)
        ax2.set_yticks(
            range(len(rows)), [_cut(f"{q}: {label}", 60) for q, label, *_ in rows], fontsize=8
        )
        ax2.invert_yaxis()
        for k in range(1, len(rows)):  # a line between the questions
            if rows[k][0] != rows[k - 1][0]:
                ax2.axhline(k - 0.5, color="0.6", linewidth=0.8)
        ax2.set_xlim(0, max(1, n) * 1.08)
        ax2.xaxis.set_major_locator(MaxNLocator(integer=True))
    else:
        ax2.set_yticks([])
        ax2.text(
            0.5,
            0.5,
            "no failing case had a named cause",
            ha="center",
            va="center",
            transform=ax2.transAxes,
            fontsize=9,
        )
    ax2.set_xlabel("students who made it", fontsize=9)
    ax2.set_title(f"named mistakes, top {top} per question (grey: {UNNAMED})", fontsize=10)
    fig.tight_layout()
    fig.savefig(path, dpi=100)
    plt.close(fig)
