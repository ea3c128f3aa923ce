"""The report's prose: Jinja2 templates filled from a study's numbers.

Each study that writes sentences has a template, ``templates/<study>.md`` in this package
(shipped in the wheel with it). The study's ``write`` gathers its numbers (plain numbers,
strings, lists and dicts: what its result holds, and which laws, cases or flights fall on which
side of a comparison) and :func:`render` fills the template with them. Every word of the report,
and every choice between two wordings (a law that "tolerates" or "does not tolerate", one law
or several, a claim that holds or not), is in the template.

The templates are Markdown with Jinja2's statements. A paragraph of the report is one line of
Markdown; in a template it may be wrapped over as many lines as reads well, as in any Markdown
file, and :func:`unwrap` joins it back into one: a line continues the one above unless either is
blank, a table row (``|``), a heading (``#``) or an image (``![``), or the line starts a list
item (``- ``). So a line break in a template is a space in the report, and a blank line ends a
paragraph: a line of statements alone (``{% if %}``, ``{% for %}``, ``{% set %}``, comments)
leaves nothing behind, a line with text or an expression on it keeps its line break (so a
wrapped line that ends in ``{% endfor %}`` still reads as a space), and an expression that
renders empty on a line of its own leaves a blank one (so the macros, each defined on a line,
go at the top, whose blank lines are dropped). ``{%-`` joins a statement to the line above, as
in Jinja2. A dict key named as a dict's method (``items``, ``keys``, ``values``,
``get``) is that method in a template: the numbers do not use those names. The filters,
beyond Jinja2's own (``join``, ``length``, ``map``, ``select``…):

``cell``
    Text as a Markdown table cell (:func:`~gtm_adaptive.reproduce.text.cell`).

Jinja2 is imported on the first :func:`render`, so that the command line does not pay for it.
"""

from __future__ import annotations

import functools
import math
import re
from collections.abc import Iterable, Mapping, Sequence

from gtm_adaptive.reproduce.text import cell, fmt, ratio_text


def names(items: Iterable[str]) -> str:
    """``a``, ``a and b``, ``a, b and c``."""
    items = [str(x) for x in items]
    if len(items) <= 2:
        return " and ".join(items)
    return ", ".join(items[:-1]) + " and " + items[-1]


def num(v: float, spec: str) -> str:
    """``v`` with ``spec``, a value that rounds to zero without its sign."""
    text = fmt(v, spec)
    try:
        return fmt(0.0, spec) if float(text) == 0.0 else text
    except ValueError:  # the en dash of a missing value
        return text


def pct(v: float) -> str:
    """A fraction as a whole percentage (no negative zero)."""
    return f"{round(100 * v):d}"


def quotient(a: float, b: float, spec: str = ".2f") -> str:
    """``a / b`` formatted, "n/a" when ``b`` is 0 or either is not finite."""
    return fmt(a / b, spec) if b and math.isfinite(a) and math.isfinite(b) else "n/a"


#: A slot's line in a template's output, before :func:`render` sets the slot's lines in.
_SLOT = "\x00slot:{}\x00"


def _own_line(line: str) -> bool:
    """Whether a line stands on its own (never joined to the one above or below)."""
    return line.startswith(("|", "#", "![", "\x00"))


#: A statement or a comment of a template.
_TAG = re.compile(r"\{%.*?%\}|\{#.*?#\}", re.DOTALL)


def keep_line_breaks(source: str) -> str:
    """A template's source with the statements that end a line of text written ``+%}``, so
    that Jinja2's ``trim_blocks`` (which drops the line break after a statement) drops it only
    after a line of statements alone."""
    out, pos = [], 0
    for m in _TAG.finditer(source):
        tag, end = m.group(), m.end()
        if (not source.startswith("\n", end) or not tag.startswith("{%")
                or tag.endswith(("-%}", "+%}"))):
            continue
        line = source[source.rfind("\n", 0, m.start()) + 1:end]
        if _TAG.sub("", line).strip():
            out.append(source[pos:end - 2] + "+%}")
            pos = end
    return "".join(out) + source[pos:]


def unwrap(text: str) -> list[str]:
    """A template's output as the report's lines: each wrapped paragraph or list item joined
    into one line (see the module's notes), the other lines as they are; the blank lines at the
    end one (a section ends with a line break, ``""`` as its last line) and none at the start."""
    out: list[str] = []
    for raw in text.split("\n"):
        line = raw.strip()
        prev = out[-1] if out else ""
        if (line and prev and not _own_line(line) and not _own_line(prev)
                and not line.startswith("- ")):
            out[-1] = f"{prev} {line}"
        else:
            out.append(line)
    while out and not out[-1]:
        out.pop()
    while out and not out[0]:
        out.pop(0)
    return [*out, ""]


FILTERS = {"fmt": fmt, "num": num, "pct": pct, "ratio": ratio_text, "quotient": quotient,
           "names": names, "cell": cell}


@functools.cache
def environment():
    """The Jinja2 environment of the report's templates (built once)."""
    import jinja2
    import jinja2.ext

    class LineBreaks(jinja2.ext.Extension):
        def preprocess(self, source, name, filename=None):
            return keep_line_breaks(source)

    env = jinja2.Environment(
        loader=jinja2.PackageLoader("gtm_adaptive.reproduce", "templates"),
        undefined=jinja2.StrictUndefined, autoescape=False, keep_trailing_newline=True,
        trim_blocks=True, lstrip_blocks=True, extensions=[LineBreaks])
    env.filters.update(FILTERS)
    return env


def render(template: str, slots: Mapping[str, Sequence[str]] | None = None,
           **numbers) -> list[str]:
    """The template ``templates/<template>`` filled with ``numbers``, as the report's lines
    (:func:`unwrap`).

    ``slots`` are parts already written (name -> their lines): the template places one with
    ``{{ slot("name") }}`` on a line of its own, and its lines are set in there as they are
    (neither joined nor wrapped). A name the template uses and ``numbers`` does not give is an
    error (``jinja2.UndefinedError``), not an empty string; so is a slot not given.
    """
    slots = slots or {}

    def slot(name: str) -> str:
        if name not in slots:
            raise KeyError(f"template {template} places slot {name!r}, not given")
        return _SLOT.format(name)

    lines = unwrap(environment().get_template(template).render(**numbers, slot=slot))
    out: list[str] = []
    for line in lines:
        name = line[len("\x00slot:"):-1] if line.startswith("\x00slot:") else None
        out.extend(slots[name] if name is not None else [line])
    return out
