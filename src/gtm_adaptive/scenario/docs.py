"""The key tables of ``scenarios/README.md``, written from the schema.

The README's prose is written by hand; its key tables lie between marker comments and are
written from :mod:`gtm_adaptive.scenario.tables` (registries included), so a key, or a law or
damage case added to its registry, is documented by running::

    python -m gtm_adaptive.scenario.docs --write

Without ``--write`` the command says whether the README is up to date (exit code 1 if not).
"""

from __future__ import annotations

import argparse
import difflib
import sys
from collections.abc import Sequence

from gtm_adaptive.parameters import FILE_STEM, REQUIRED, UNSET, Derived, Key, Registered
from gtm_adaptive.scenario.tables import COMMAND_ELEMENT, TABLES, TOP
from gtm_adaptive.tomltext import toml_value

#: The generated blocks: name -> (opening marker, closing marker).
MARKERS = {
    name: (f"<!-- {name}: written by `python -m gtm_adaptive.scenario.docs --write` -->",
           f"<!-- end of {name} -->")
    for name in ("keys", "command element keys")
}


def _cell(text: str) -> str:
    return text.replace("|", "\\|").replace("\n", " ")


def _math(text: str) -> str:
    return text.replace("<=", "≤").replace(">=", "≥")


def allowed_text(key: Key) -> str:
    """The ``allowed`` column of one key."""
    if key.kind == "bool":
        return "true, false"
    if key.kind == "str":
        return "a string"
    if key.kind in ("name", "path", "choice"):
        return key.range_text()
    if key.kind == "level":
        return _math(key.range_text())
    if key.kind == "elements":
        return f"an array of tables, [[{key.element.__table__.name}]] (keys below)"
    if key.kind == "int":
        return "integer, " + _math(key.range_text())
    if key.kind == "floats":
        count = f"{key.length} numbers [p, q, r]" if key.length == 3 else "numbers"
        return f"{count}, each {_math(key.range_text())}"
    if key.kind == "choices":
        least = (", at least one" if key.min_items == 1
                 else f", at least {key.min_items}" if key.min_items else "")
        return f"distinct{least}, each {key.range_text()}"
    return _math(key.range_text())


def default_text(key: Key) -> str:
    """The ``default`` column of one key."""
    d = key.default
    if d is REQUIRED or d is UNSET or d is FILE_STEM:
        return repr(d)
    if isinstance(d, Derived):
        return d.text
    if isinstance(key.choices, Registered) and key.kind == "choice":
        d = key.default_value
    return f"`{toml_value(d)}`"


def key_table(keys: Sequence[Key]) -> str:
    """A markdown table of ``keys``: key, meaning, unit, default, allowed."""
    lines = ["| key | meaning | unit | default | allowed |", "|---|---|---|---|---|"]
    for k in keys:
        lines.append(f"| `{k.name}` | {_cell(k.doc)} | {_cell(k.unit) or '–'} | "
                     f"{_cell(default_text(k))} | {_cell(allowed_text(k))} |")
    return "\n".join(lines)


def _law_sections(table) -> list[str]:
    subs = table.nested_tables()
    out = [
        "### `[adaptation.<law>]`",
        "",
        ("Each adaptive law registered in `gtm_adaptive.fcc.laws` declares its own keys, which "
         "form its table `[adaptation.<law>]` (`--set adaptation.<law>.<key>=value`). The keys "
         "of every registered law are accepted and take their defaults whichever law "
         "`adaptation.law` selects, so that a campaign can sweep them; the flight reads the "
         "selected law's."),
    ]
    for sub in subs:
        law = sub.name.rsplit(".", 1)[-1]
        out += ["", f"#### `[{sub.name}]`: {sub.title}", ""]
        out.append(key_table(sub.keys) if sub.keys else
                   f"`{law}` has no keys of its own: its gain and basis are the shared "
                   "`[adaptation]` keys.")
    return out


def generated_blocks() -> dict[str, str]:
    """The text of each generated block, registries read now."""
    keys = ["### Top level", "", key_table(TOP.keys)]

    def add(table) -> None:
        keys.extend(["", f"### `[{table.name}]`", "", key_table(table.keys)])
        for key in table.keys:  # an array of tables of its own ([[atmosphere.gusts]])
            if key.kind == "elements":
                element = key.element.__table__
                keys.extend(["", f"#### `[[{element.name}]]`: {element.title}", "",
                             key_table(element.keys)])
        if table.nested is not None:
            keys.extend(["", *_law_sections(table)])
        for _, cls in table.subtables:
            add(cls.__table__)

    for table in TABLES:
        if table.name == "commands":
            continue  # written by hand after these tables, its element keys generated below
        add(table)
    return {"keys": "\n".join(keys),
            "command element keys": key_table(COMMAND_ELEMENT.keys)}


def render(readme: str) -> str:
    """``readme`` with every generated block rewritten from the schema.

    Raises
    ------
    ValueError
        If a block's markers are missing.
    """
    out = readme
    for name, text in generated_blocks().items():
        begin, end = MARKERS[name]
        i, j = out.find(begin), out.find(end)
        if i < 0 or j < i:
            raise ValueError(f"the README has no block {name!r}: add the lines {begin!r} and "
                             f"{end!r} where it goes")
        out = out[: i + len(begin)] + "\n" + text + "\n" + out[j:]
    return out


def main(argv: list[str] | None = None) -> int:
    from gtm_adaptive.paths import scenarios_dir

    ap = argparse.ArgumentParser(prog="python -m gtm_adaptive.scenario.docs",
                                 description=__doc__.split("\n\n")[0])
    ap.add_argument("--write", action="store_true", help="rewrite scenarios/README.md")
    args = ap.parse_args(argv)
    path = scenarios_dir() / "README.md"
    current = path.read_text(encoding="utf-8")
    wanted = render(current)
    if args.write:
        if wanted != current:
            path.write_text(wanted, encoding="utf-8")
            print(f"rewrote the key tables of {path}", file=sys.stderr)
        return 0
    if wanted == current:
        print(f"{path} is up to date", file=sys.stderr)
        return 0
    sys.stdout.writelines(difflib.unified_diff(current.splitlines(True), wanted.splitlines(True),
                                               str(path), "from the schema"))
    return 1


if __name__ == "__main__":  # pragma: no cover
    sys.exit(main())
