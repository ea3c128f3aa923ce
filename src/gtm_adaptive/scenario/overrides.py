"""``--set`` overrides: ``dotted.key=value`` strings applied to the parsed file before validation.

The value is read as a TOML value (``0.1``, ``true``, ``"fixed"``, ``[1.0, 2.0]``); text that is
not TOML is taken as a string (``adaptation.mode=fixed``). An element of a list is addressed by
its index (``adaptation.gamma[1]=500``, ``commands.q[0].amplitude_deg_s=5``); a list the file
leaves to its default starts from that default, and one index past the end of an array of tables
appends an element. Overrides pass the same checks as the file, and a message about a value an
override set names the override.
"""

from __future__ import annotations

import copy
import re
import tomllib
from collections.abc import Sequence
from typing import Any

from gtm_adaptive.errors import ScenarioError
from gtm_adaptive.scenario import nesting
from gtm_adaptive.scenario.tables import max_nesting
from gtm_adaptive.scenario.validate import Context, build, refuse_deep
from gtm_adaptive.tomltext import display_text

_SEGMENT = re.compile(r"([A-Za-z0-9_-]+)((?:\[[0-9]{1,9}\])*)")
_BARE_TEXT_START = re.compile(r"""^\s*[\[{"']""")


def path_parts(key: str) -> list[str | int] | None:
    """An override's key as its path: ``"commands.q[0].amplitude_deg_s"`` as
    ``["commands", "q", 0, "amplitude_deg_s"]``; None if it is not a key."""
    parts: list[str | int] = []
    for segment in key.split("."):
        m = _SEGMENT.fullmatch(segment.strip())
        if not m:
            return None
        parts.append(m.group(1))
        parts.extend(int(i) for i in re.findall(r"\[([0-9]+)\]", m.group(2)))
    return parts


def _path_text(parts: Sequence[str | int]) -> str:
    out = ""
    for p in parts:
        out += f"[{p}]" if isinstance(p, int) else (f".{p}" if out else p)
    return out


class _NotTOML(Exception):
    pass


def _parse_value(text: str) -> Any:
    """The TOML value of ``text``, or the stripped text itself if it is not TOML."""
    try:
        parsed = tomllib.loads(f"v = {text}")
    except (tomllib.TOMLDecodeError, ValueError) as exc:
        if _BARE_TEXT_START.match(text) or not text.strip():
            raise _NotTOML(str(exc)) from None
        return text.strip()
    if set(parsed) != {"v"}:  # the text ran on into further keys
        raise _NotTOML("more than one value")
    return parsed["v"]


def apply_override(raw: dict[str, Any], item: str, ctx: Context) -> None:
    """Apply one ``--set`` string to the parsed file ``raw`` (in place).

    Raises
    ------
    ScenarioError
        For a malformed override (no ``=``, not a key, not a value, an index out of range, a key
        that is not a table or list where the path needs one).
    """
    source = display_text(ctx.source)
    shown = display_text(item)
    if "=" not in item:
        raise ScenarioError(f"{source}: override --set {shown}: expected key=value, e.g. "
                            "duration_s=120 or adaptation.gamma[1]=500")
    key_text, value_text = item.split("=", 1)
    parts = path_parts(key_text.strip())
    if not parts or not isinstance(parts[0], str):
        raise ScenarioError(f"{source}: override --set {shown}: "
                            f"{display_text(repr(key_text.strip()))} is not a key; use dotted "
                            "names with optional [index], e.g. tuner.window_s or controller.kp[1]")
    limit = max_nesting()
    if len(parts) > limit:
        raise ScenarioError(f"{source}: override --set {shown}: the key has {len(parts)} levels; "
                            f"allowed: at most {limit}, as the deepest key, "
                            "commands.<axis>[i].<key>")
    room = limit - len(parts)
    if nesting.overflow(f"v = {value_text}", room, limit) is not None:
        raise ScenarioError(f"{source}: override --set {shown}: the value nests too deep (arrays, "
                            f"inline tables, dotted keys); allowed: at most {room} levels under "
                            f"{_path_text(parts)} (a scenario nests at most {limit} levels, as "
                            "commands.<axis>[i].<key>)")
    try:
        value = _parse_value(value_text)
    except _NotTOML as exc:
        raise ScenarioError(f"{source}: override --set {shown}: the value "
                            f"{display_text(repr(value_text))} is not a TOML value "
                            f"({display_text(str(exc))}); e.g. 0.1, true, \"fixed\", [1.0, 2.0]"
                            ) from None
    ctx.origin[_path_text(parts)] = item.strip()
    refuse_deep(value, ctx, parts)
    _set(raw, parts, value, item, ctx)


def _fail(ctx: Context, item: str, message: str) -> ScenarioError:
    return ScenarioError(f"{display_text(ctx.source)}: override --set {display_text(item)}: "
                         f"{message}")


def _set(raw: dict[str, Any], parts: list[str | int], value: Any, item: str,
         ctx: Context) -> None:
    node: Any = raw
    for depth, part in enumerate(parts[:-1]):
        nxt = parts[depth + 1]
        if isinstance(part, str):
            if not isinstance(node, dict):
                raise _fail(ctx, item, f"{_path_text(parts[:depth])} is not a table")
            if part not in node:
                node[part] = (_current_list(raw, parts[: depth + 1], ctx, item)
                              if isinstance(nxt, int) else {})
            node = node[part]
        else:
            node = _index(node, part, _path_text(parts[: depth + 1]), item, ctx,
                          allow_append=isinstance(nxt, str))
    last = parts[-1]
    if isinstance(last, str):
        if not isinstance(node, dict):
            raise _fail(ctx, item, f"{_path_text(parts[:-1])} is not a table")
        if len(parts) == 2 and parts[0] == "trim" and last in ("mach", "kcas"):
            other = "kcas" if last == "mach" else "mach"
            if f"trim.{other}" not in ctx.origin:
                node.pop(other, None)  # an override of one replaces the file's other
        node[last] = value
        return
    if not isinstance(node, list):
        raise _fail(ctx, item, f"{_path_text(parts[:-1])} is not a list")
    if last > len(node) or (last == len(node) and not isinstance(value, dict)):
        raise _fail(ctx, item, f"index {last} is out of range; {_path_text(parts[:-1])} has "
                    f"{len(node)} items (allowed: 0..{len(node) - 1})")
    if last == len(node):
        node.append(value)
    else:
        node[last] = value


def _index(node: Any, i: int, here: str, item: str, ctx: Context, allow_append: bool) -> Any:
    if not isinstance(node, list):
        raise _fail(ctx, item, f"{here} is not a list")
    if i == len(node) and allow_append:
        node.append({})
    if i >= len(node):
        raise _fail(ctx, item, f"index {i} is out of range; the list has {len(node)} items")
    return node[i]


def _current_list(raw: dict[str, Any], parts: Sequence[str | int], ctx: Context,
                  item: str) -> list[Any]:
    """The value a list has before an indexed override, when the file leaves it to its default."""
    try:
        current: Any = build(copy.deepcopy(raw), ctx).resolved()
    except ScenarioError as exc:
        raise _fail(ctx, item, f"needs the current value of {_path_text(parts)}, but the "
                    f"scenario does not validate: {exc}") from None
    for part in parts:
        try:
            current = current[part]
        except (KeyError, IndexError, TypeError):
            raise _fail(ctx, item, f"unknown key {_path_text(parts)}") from None
    if not isinstance(current, list):
        raise _fail(ctx, item, f"{_path_text(parts)} is not a list")
    return copy.deepcopy(current)
