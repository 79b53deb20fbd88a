"""Finding, naming and reading what students handed in (trusted code; every byte is untrusted).

Every file given gets a row: :func:`find_submissions` lists every file under the folders given
(hidden files included, symbolic links listed but never followed, hidden folders listed as one
entry each and not entered), and :func:`read_submission` turns one of them into the code cells of
a notebook or raises :class:`Invalid` with a one-line reason. Suffixes are matched without regard
to case; ``x.ipynb.json`` (what some browsers save) is read as a notebook.

Names: :func:`row_names` gives each file a unique, printable, short name for the gradebook (the
file name, with parent folders where names collide; bytes that are not UTF-8 and unprintable
characters escaped; long names cut and told apart by a hash), and :func:`feedback_name` a file
name for its feedback that no other row name maps to.

>>> read_notebook(b'{"cells": [], "nbformat": 4}', "rotations")
Traceback (most recent call last):
...
grader.grade.submissions.Invalid: the notebook has no code cells
>>> printable("caf\\udce9 \\n.ipynb"), feedback_name("first last.ipynb")
('caf\\\\xe9 \\\\n.ipynb', 'first_last.ipynb~4672c0690f.md')
"""

import hashlib
import json
import os
import re
import stat
import struct
import unicodedata
import zipfile
from pathlib import Path

from .limits import Limits

CAPS = Limits()
"""What reading a submission may take (:class:`~grader.grade.limits.Limits`: the largest notebook
read, loose or in a zip; the largest zip, its most entries (an otter export holds a handful) and
its total uncompressed size; the longest row name, beyond which a name is cut and gets a hash)."""


class Invalid(Exception):
    """A submission that cannot be graded; the message is the one-line detail."""


# --------------------------------------------------------------------------- finding and naming


def find_submissions(paths):
    """Every file named by ``paths``, in a stable order: files as given, folders searched through.

    Nothing is left out and nothing is followed: symbolic links (to files or folders) are listed
    as they are, a hidden folder (``.ipynb_checkpoints``, ``.git``) is listed as one entry and not
    entered, and so is a folder that cannot be listed (its row says why). Folders are walked with
    a stack, not by recursion, so no depth stops the class. The same path given twice is listed
    once; distinct paths are never merged. Raises ``FileNotFoundError`` naming a path that does
    not exist (a typo in the command, not a submission).
    """
    missing = [str(p) for p in paths if not os.path.lexists(p)]
    if missing:
        raise FileNotFoundError(f"no such file or folder: {', '.join(missing)}")
    found, seen = [], set()
    for p in map(Path, paths):
        for f in _walk(p) if p.is_dir() and not p.is_symlink() else [p]:
            key = os.path.abspath(f)
            if key not in seen:
                seen.add(key)
                found.append(f)
    return found


def _walk(top):
    """The files under ``top`` in ``os.walk`` order (a folder's files, sorted, then its folders),
    with hidden folders, links and folders that cannot be listed as entries of their own."""
    out, stack = [], [top]
    while stack:
        folder = stack.pop()
        try:
            with os.scandir(folder) as it:
                entries = sorted(it, key=lambda e: e.name)
        except OSError:
            out.append(folder)  # cannot be listed: one row says so
            continue
        inner = []
        for e in entries:
            try:
                enter = e.is_dir(follow_symlinks=False) and not e.name.startswith(".")
            except OSError:
                enter = False
            (inner if enter else out).append(Path(folder, e.name))
        stack += reversed(inner)
    return out


def _bytes(text):
    """The bytes of a name: a file name's own bytes, or UTF-8 (any lone surrogate passed)."""
    if not isinstance(text, str):
        return bytes(text)
    try:
        return text.encode("utf-8", "surrogateescape")
    except UnicodeEncodeError:
        return text.encode("utf-8", "surrogatepass")


def printable(text):
    """``text`` (a file name, maybe holding bytes that are not UTF-8) in printable characters:
    undecodable bytes as ``\\xNN``, other unprintable characters escaped, ``\\`` doubled."""
    out = []
    for ch in _bytes(text).decode("utf-8", "surrogateescape"):
        if "\udc80" <= ch <= "\udcff":  # a byte that is not UTF-8
            out.append(f"\\x{ord(ch) - 0xDC00:02x}")
        elif ch == "\\":
            out.append("\\\\")
        elif not ch.isprintable():
            out.append(ascii(ch)[1:-1])
        else:
            out.append(ch)
    return "".join(out)


def _digest(text, n=10):
    return hashlib.sha256(_bytes(text)).hexdigest()[:n]


def _short(text):
    return text if len(text) <= CAPS.name else f"{text[: CAPS.name - 12]}~{_digest(text)}"


def fold(name):
    """The form in which two names count as the same: NFC and case folded (``Ann.ipynb`` and
    ``ann.ipynb`` share a file on a case-insensitive disk; an NFC and an NFD ``José`` look alike).

    >>> fold("ANN.ipynb") == fold("ann.ipynb"), fold("Jose\u0301") == fold("Jos\u00e9")
    (True, True)
    """
    return unicodedata.normalize("NFC", unicodedata.normalize("NFC", name).casefold())


def _parents_differ(group, parts):
    """Whether the folders of ``group`` tell its files apart (not for ``Ann`` and ``ann`` side
    by side, where adding folders would only lengthen both names)."""
    return len({fold("/".join(parts[f][:-1])) for f in group}) > 1


def row_names(files, kept=None):
    """``{file: name}``: unique under :func:`fold`, printable, at most :data:`CAPS.name`
    characters each. ``kept`` (``{file: name}``, from the journal of an earlier run) keeps the
    names files had before, so a file has one name in every output and every resume.

    >>> row_names(["a/Ann.ipynb", "a/ann.ipynb"])["a/ann.ipynb"].startswith("ann.ipynb~")
    True
    """
    kept = kept or {}
    out, taken = {}, set()
    for f in files:
        if f in kept and fold(kept[f]) not in taken:
            out[f] = kept[f]
            taken.add(fold(kept[f]))
    free = [f for f in files if f not in out]
    parts = {f: Path(os.path.abspath(f)).parts for f in free}
    depth = dict.fromkeys(free, 1)
    for _ in range(8):  # add parent folders to the names that collide, and only to those
        names = {f: "/".join(parts[f][-depth[f] :]) for f in free}
        groups = {}
        for f in free:
            groups.setdefault(fold(names[f]), []).append(f)
        grow = [
            f
            for key, group in groups.items()
            if key in taken or (len(group) > 1 and _parents_differ(group, parts))
            for f in group
            if len(parts[f]) > depth[f]
        ]
        if not grow:
            break
        for f in grow:
            depth[f] += 1
    for f in free:
        name = _short(printable(names[f]))
        if fold(name) in taken:  # alike in every folder, or only by case: the path's hash
            name = _short(f"{name[: CAPS.name - 12]}~{_digest(os.path.abspath(f))}")
        taken.add(fold(name))
        out[f] = name
    return {f: out[f] for f in files}


_SAFE = re.compile(r"[^A-Za-z0-9._-]")
_HASHED = re.compile(r"~[0-9a-f]{10}$", re.I)


def feedback_name(name):
    """The feedback file name of a row: the row name where it is a safe file name, else the safe
    characters of it and a hash of the whole name (so no two rows share a feedback file)."""
    safe = _SAFE.sub("_", name)
    if safe != name or len(safe) > 80 or safe.startswith(".") or _HASHED.search(safe):
        safe = f"{re.sub('^[.]', '_', safe[:80])}~{_digest(name)}"  # never a hidden file
    return safe + ".md"


def file_hash(path):
    """SHA-256 of the file's bytes (of the link text for a symbolic link); never follows links
    and never blocks on a pipe."""
    h = hashlib.sha256()
    try:
        if os.path.islink(path):
            h.update(b"symlink:" + os.fsencode(os.readlink(path)))
            return h.hexdigest()
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
        with os.fdopen(fd, "rb") as f:
            if not stat.S_ISREG(os.fstat(fd).st_mode):
                return "not-a-file"
            for block in iter(lambda: f.read(1 << 20), b""):
                h.update(block)
    except OSError:
        return "unreadable"
    return h.hexdigest()


# --------------------------------------------------------------------------- reading


def _cell_source(cell, index):
    src = cell.get("source", "")
    if isinstance(src, list) and all(isinstance(s, str) for s in src):
        return "".join(src)
    if isinstance(src, str):
        return src
    raise Invalid(f"cell {index} has a malformed source (not text)")


def error_text(err):
    """One line naming the error; an ``OSError`` by its reason alone, never its file names (they
    are the instructor's paths, and the detail goes into the student's feedback).

    >>> error_text(PermissionError(13, "Permission denied", "/home/prof/class/a.ipynb"))
    'PermissionError: Permission denied'
    """
    kind = type(err)
    name = kind.__name__ if kind.__module__ == "builtins" else f"{kind.__module__}.{kind.__name__}"
    reason = err.strerror if isinstance(err, OSError) and err.strerror else err
    return " ".join(f"{name}: {reason}".split())[:100]


def parse_notebook(data, name):
    """The notebook (a dict) given as bytes, for assignment ``name``; raises :class:`Invalid`
    with a one-line reason for anything that is not such a notebook."""
    if not data.strip():
        raise Invalid("the file is empty")
    if len(data) > CAPS.notebook:
        raise Invalid(f"the notebook is larger than {CAPS.notebook >> 20} MB")
    try:
        nb = json.loads(data.decode("utf-8"))
    except UnicodeDecodeError:
        raise Invalid("not a text file (a notebook is JSON text)") from None
    except RecursionError:
        raise Invalid("not a notebook: JSON nested too deeply") from None
    except ValueError as err:  # JSONDecodeError, and integers past Python's digit limit
        raise Invalid(f"not valid JSON (a corrupt notebook?): {error_text(err)}") from None
    if not isinstance(nb, dict) or not isinstance(nb.get("cells"), list):
        raise Invalid("JSON, but not a Jupyter notebook (no list of cells)")
    if nb.get("nbformat") != 4:
        raise Invalid(
            f"nbformat {printable(repr(nb.get('nbformat'))[:20])} is not supported "
            f"(Jupyter notebooks are 4)"
        )
    meta = nb.get("metadata") if isinstance(nb.get("metadata"), dict) else {}
    spec = meta.get("kernelspec") if isinstance(meta.get("kernelspec"), dict) else {}
    info = meta.get("language_info") if isinstance(meta.get("language_info"), dict) else {}
    language = spec.get("language") or info.get("name") or "python"
    kernel = spec.get("name") or "python3"
    if (
        not isinstance(language, str)
        or not isinstance(kernel, str)
        or language.lower() != "python"
        or not kernel.lower().startswith(("python", "ipython"))
    ):
        raise Invalid(
            f"the notebook's kernel is {printable(repr(kernel)[:40])} "
            f"({printable(str(language)[:20])}), not Python"
        )
    otter = meta.get("otter") if isinstance(meta.get("otter"), dict) else {}
    named = otter.get("assignment_name")
    if named is not None and named != name:
        raise Invalid(
            f"this is a notebook of the assignment {printable(repr(named)[:40])}, not {name!r}"
        )
    return nb


def code_cells(nb):
    """Code cells (text) of a parsed notebook; cells tagged ``otter_ignore`` are left out, as
    otter leaves them out. Raises :class:`Invalid` if there are none."""
    cells = []
    for index, cell in enumerate(nb["cells"]):
        if not isinstance(cell, dict):
            raise Invalid(f"cell {index} is not a notebook cell")
        if cell.get("cell_type") != "code":
            continue
        m = cell.get("metadata") if isinstance(cell.get("metadata"), dict) else {}
        tags = m.get("tags") if isinstance(m.get("tags"), list) else []
        ignored = isinstance(m.get("otter"), dict) and m["otter"].get("ignore")
        if "otter_ignore" in tags or ignored:
            continue
        cells.append(_cell_source(cell, index))
    if not cells:
        raise Invalid("the notebook has no code cells")
    return cells


def read_notebook(data, name):
    """Code cells (text) of a notebook given as bytes, for assignment ``name``
    (:func:`parse_notebook`, then :func:`code_cells`)."""
    return code_cells(parse_notebook(data, name))


def _zip_directory(f, size):
    """Refuse, before the zip's central directory is parsed, a zip with too many entries."""
    tail_size = min(size, 22 + 65535)
    f.seek(size - tail_size)
    tail = f.read(tail_size)
    at = tail.rfind(b"PK\x05\x06")
    if at < 0 or at + 22 > len(tail):
        raise Invalid("not a readable zip file (no end of central directory)")
    entries, directory = struct.unpack("<HI", tail[at + 10 : at + 16])
    if entries == 0xFFFF or directory == 0xFFFFFFFF:
        raise Invalid("a ZIP64 archive: far too big for an otter export")
    if entries > CAPS.zip_entries or directory > CAPS.zip_entries * 400:
        raise Invalid(
            f"the zip holds more than {CAPS.zip_entries} entries (an otter export holds a few)"
        )
    f.seek(0)


def read_zip(f, size, name):
    """Code cells of the notebook inside an otter export zip (``<assignment>.ipynb`` at its top),
    from the open binary file ``f`` of ``size`` bytes."""
    return read_notebook(_zip_notebook(f, size, name), name)


def _zip_notebook(f, size, name):
    """The bytes of ``<name>.ipynb`` inside an otter export zip, within the caps."""
    if size > CAPS.zip:
        raise Invalid(f"the zip is larger than {CAPS.zip >> 20} MB")
    _zip_directory(f, size)
    try:
        with zipfile.ZipFile(f) as zf:
            infos = zf.infolist()
            if len(infos) > CAPS.zip_entries:
                raise Invalid(f"the zip holds more than {CAPS.zip_entries} entries")
            if sum(i.file_size for i in infos) > CAPS.unzipped:
                raise Invalid(f"the zip unpacks to more than {CAPS.unzipped >> 20} MB")
            notebooks = [
                i
                for i in infos
                if i.filename.lower().endswith(".ipynb")
                and "/" not in i.filename
                and not i.filename.startswith(".")
            ]
            if len(notebooks) != 1:
                raise Invalid(
                    f"not an otter export: the zip holds {len(notebooks)} notebooks at "
                    f"its top level (expected {name}.ipynb)"
                )
            info = notebooks[0]
            if info.filename != f"{name}.ipynb":
                raise Invalid(
                    f"the zip's notebook is {printable(repr(info.filename)[:60])}, "
                    f"expected '{name}.ipynb' (another assignment, or renamed?)"
                )
            if info.file_size > CAPS.notebook:
                raise Invalid(f"the notebook in the zip is larger than {CAPS.notebook >> 20} MB")
            with zf.open(info) as member:
                data = member.read(CAPS.notebook + 1)
    except Invalid:
        raise
    except Exception as err:  # noqa: BLE001 - zipfile, zlib, bz2 and lzma raise many kinds
        raise Invalid(f"not a readable zip file ({error_text(err)})") from None
    return data


def kind_of(path):
    """``"notebook"``, ``"zip"`` or ``None`` from the file name (any case)."""
    lower = _bytes(Path(path).name).lower()
    if lower.endswith((b".ipynb", b".ipynb.json")):
        return "notebook"
    if lower.endswith(b".zip"):
        return "zip"
    return None


def read_submission(path, name):
    """Code cells of one submission file, or :class:`Invalid` saying why it cannot be graded."""
    return code_cells(load_submission(path, name))


def load_submission(path, name):
    """The notebook (a dict) of one submission file, a notebook or otter's export zip, read with
    the same refusals and caps as for grading (links, pipes, sizes, zip entries); raises
    :class:`Invalid` saying why it cannot be read."""
    path = Path(path)
    try:
        st = os.lstat(path)
    except OSError:
        raise Invalid("no such file") from None
    if stat.S_ISLNK(st.st_mode):
        raise Invalid("a symbolic link: links are never followed (hand in the file itself)")
    if stat.S_ISDIR(st.st_mode):
        if path.name.startswith("."):
            raise Invalid("a hidden folder: not searched (move a submission out of it)")
        try:
            os.scandir(path).close()
            reason = "it could not be listed"
        except OSError as err:
            reason = error_text(err)
        raise Invalid(f"a folder the grader could not list ({reason}): nothing in it was graded")
    if not stat.S_ISREG(st.st_mode):
        raise Invalid("not a regular file (a pipe, socket or device)")
    kind = kind_of(path)
    if kind is None:
        suffix = printable(path.suffix)[:20]
        if suffix.lower() == ".py":
            raise Invalid(
                "a Python file, not a notebook: submit the .ipynb (or otter's export zip)"
            )
        raise Invalid(f"a {suffix or 'suffix-less'} file: submit the .ipynb or otter's export zip")
    try:
        fd = os.open(path, os.O_RDONLY | os.O_NOFOLLOW | os.O_NONBLOCK)
    except OSError as err:
        raise Invalid(f"cannot be opened ({error_text(err)})") from None
    with os.fdopen(fd, "rb") as f:
        st = os.fstat(fd)
        if not stat.S_ISREG(st.st_mode):
            raise Invalid("not a regular file")
        data = _zip_notebook(f, st.st_size, name) if kind == "zip" else f.read(CAPS.notebook + 1)
    return parse_notebook(data, name)


# --------------------------------------------------------------------------- written answers

PLACEHOLDER = "_Type your answer here, replacing this text._"
"""What otter puts in a written answer cell of the student notebook."""


def _text(cell):
    source = cell.get("source", "") if isinstance(cell, dict) else ""
    return "".join(source) if isinstance(source, list) else str(source)


def written_answers(nb, questions):
    """``{question: answer}``: the cells between each ``<!-- BEGIN QUESTION -->`` prompt of a
    written question and its ``<!-- END QUESTION -->`` (otter's markers in the student notebook),
    matched to ``questions`` in order. An untouched or empty answer gives ``""``. Raises
    ``ValueError`` if the notebook has not as many written questions as ``questions``.

    >>> nb = {"cells": [{"cell_type": "markdown", "source": "<!-- BEGIN QUESTION -->\\n\\n## DoF"},
    ...                 {"cell_type": "markdown", "source": "Two: q1 and q2."},
    ...                 {"cell_type": "markdown", "source": "<!-- END QUESTION -->\\n\\n## FK"}]}
    >>> written_answers(nb, ["dof"])
    {'dof': 'Two: q1 and q2.'}
    """
    begin, end = "<!-- BEGIN QUESTION -->", "<!-- END QUESTION -->"
    blocks, current = [], None
    for cell in nb.get("cells", ()):
        text = _text(cell).lstrip()
        if text.startswith(end) and current is not None:
            blocks.append(current)
            current = None
        if text.removeprefix(end).lstrip().startswith(begin):  # a prompt (maybe right after one)
            current = []
        elif current is not None:
            answer = text.replace(PLACEHOLDER, "").strip()
            if answer:
                current.append(answer)
    if len(blocks) != len(questions):
        raise ValueError(
            f"the notebook has {len(blocks)} written question(s), the assignment "
            f"{len(questions)} ({', '.join(questions)}): were cells deleted?"
        )
    return {q: "\n\n".join(b) for q, b in zip(questions, blocks)}


__all__ = [
    "Invalid",
    "find_submissions",
    "row_names",
    "feedback_name",
    "printable",
    "file_hash",
    "error_text",
    "parse_notebook",
    "code_cells",
    "read_notebook",
    "read_zip",
    "read_submission",
    "load_submission",
    "kind_of",
    "CAPS",
    "PLACEHOLDER",
    "written_answers",
]
