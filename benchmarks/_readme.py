"""Write one script's section of ``benchmarks/README.md``, leaving the other sections alone.

Each section sits between ``<!-- NAME:start -->`` and ``<!-- NAME:end -->`` markers.

>>> replace_section("a\\n", "x", "T")
'a\\n\\n<!-- x:start -->\\nT\\n<!-- x:end -->\\n'
>>> replace_section(replace_section("a\\n", "x", "T"), "x", "U").count("U")
1
"""

import re
from pathlib import Path

README = Path(__file__).with_name("README.md")


def replace_section(text, name, body):
    """``text`` with the section ``name`` set to ``body`` (appended when it has none yet)."""
    start, end = f"<!-- {name}:start -->", f"<!-- {name}:end -->"
    section = f"{start}\n{body}\n{end}"
    if start in text and end in text:
        return re.sub(
            re.escape(start) + r".*?" + re.escape(end), lambda _: section, text, flags=re.S
        )
    return text.rstrip("\n") + "\n\n" + section + "\n"


def write_section(name, body, readme=README):
    """Replace section ``name`` of ``readme`` (created if missing) with ``body``."""
    readme = Path(readme)
    old = readme.read_text() if readme.is_file() else "# Benchmarks\n"
    readme.write_text(replace_section(old, name, body))
