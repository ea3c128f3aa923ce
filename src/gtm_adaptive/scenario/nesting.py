"""Bounding how deep a scenario nests, before anything recurses into it.

``tomllib`` parses arrays and inline tables recursively, and so does everything that walks the
parsed data: a few hundred nested brackets exhaust Python's stack. No scenario key nests deeper
than :func:`~gtm_adaptive.scenario.tables.max_nesting` levels, so deeper text is refused first,
by :func:`overflow` on the text (which does not recurse, and also bounds dotted keys, which
``tomllib`` parses in quadratic time), then by :func:`too_deep` on the parsed data (which adds up
the levels that headers, dotted keys and brackets make together).
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any


def overflow(text: str, brackets: int, parts: int) -> tuple[int, str] | None:
    """Where ``text`` first nests deeper than allowed, before any parser sees it.

    Two things nest in TOML text: arrays and inline tables (brackets), and dotted keys and
    table headers (``a.b.c = 1``, ``[a.b.c]``). ``tomllib`` recurses into the first and takes
    time quadratic in the length of the second, so both are bounded here. Brackets and dots
    inside strings and comments do not count. The scan tokenizes only TOML's strings, comments,
    keys and brackets; text that is not valid TOML is left for the parser to refuse.

    Parameters
    ----------
    text : str
        TOML text.
    brackets : int
        Most arrays and inline tables allowed open at once.
    parts : int
        Most parts allowed in one dotted key or table header.

    Returns
    -------
    (int, str) or None
        The 1-based line and ``"brackets"`` or ``"key"``, or None if the text stays within both.
    """
    stack: list[str] = []  # the open brackets
    line = 1
    line_start = True  # nothing but whitespace since the last newline
    in_key = True  # where a key is expected: a line's start at the top, after "{" or ","
    count = 0  # parts of the key being read
    i, n = 0, len(text)
    while i < n:
        ch = text[i]
        if ch == "\n":
            line += 1
            line_start = True
            if not stack:
                in_key, count = True, 0
            i += 1
            continue
        if ch in " \t\r":
            i += 1
            continue
        if ch == "#":
            j = text.find("\n", i)
            i = n if j < 0 else j
            continue
        if ch == "[" and line_start and not stack:  # a table header, on one line
            count, j = 1, i + 1
            while j < n and text[j] not in "\n#":
                if text[j] in "\"'":
                    j, line = _skip_string(text, j, text[j], False, line)
                    continue
                if text[j] == ".":
                    count += 1
                    if count > parts:
                        return line, "key"
                j += 1
            i, line_start, in_key = j, False, False
            continue
        line_start = False
        if ch in "\"'":
            if in_key:
                count = max(count, 1)
            i, line = _skip_string(text, i, ch, text.startswith(ch * 3, i), line)
            continue
        if in_key:
            if ch == ".":
                count += 1
                if count > parts:
                    return line, "key"
            elif ch == "=":
                in_key, count = False, 0
            elif ch == "}" and stack and stack[-1] == "{":  # an empty inline table
                stack.pop()
                in_key = False
            else:
                count = max(count, 1)
            i += 1
            continue
        if ch in "[{":
            stack.append(ch)
            if len(stack) > brackets:
                return line, "brackets"
            if ch == "{":
                in_key, count = True, 0
        elif ch in "]}":
            if stack:
                stack.pop()
        elif ch == "," and stack and stack[-1] == "{":
            in_key, count = True, 0
        i += 1
    return None


def _skip_string(text: str, i: int, quote: str, triple: bool, line: int) -> tuple[int, int]:
    """Index after the string that opens at ``i``, and the line reached."""
    n = len(text)
    if triple:
        j = i + 3
        while j < n:
            if quote == '"' and text[j] == "\\":
                if j + 1 < n and text[j + 1] == "\n":
                    line += 1
                j += 2
                continue
            if text.startswith(quote * 3, j):
                return j + 3, line
            if text[j] == "\n":
                line += 1
            j += 1
        return n, line
    j = i + 1
    while j < n:
        c = text[j]
        if quote == '"' and c == "\\":
            j += 2
            continue
        if c == quote:
            return j + 1, line
        if c == "\n":  # an unterminated string: the parser says so
            return j, line
        j += 1
    return n, line


def too_deep(value: Any, limit: int,
             start: Sequence[str | int] = ()) -> tuple[str | int, ...] | None:
    """The path of the first item of ``value`` that lies deeper than ``limit`` levels, or None.

    A level is one step of a path: a table's key or an array's index. ``start`` is where
    ``value`` itself lies (its levels count too). The walk uses a stack, not recursion.
    """
    if len(start) > limit:
        return tuple(start)
    stack: list[tuple[Any, tuple[str | int, ...]]] = [(value, tuple(start))]
    while stack:
        node, path = stack.pop()
        if isinstance(node, dict):
            children = node.items()
        elif isinstance(node, list):
            children = enumerate(node)
        else:
            continue
        for k, child in children:
            child_path = (*path, k)
            if len(child_path) > limit:
                return child_path
            if isinstance(child, (dict, list)):
                stack.append((child, child_path))
    return None
