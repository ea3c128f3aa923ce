"""``gtm-adaptive schema [scenario|campaign]``: the JSON Schema of scenario or campaign files.

The schema is written from the declarations (:mod:`gtm_adaptive.parameters`,
:mod:`gtm_adaptive.campaign.keys`), registries included, so it holds every key's type, range,
allowed strings, default and meaning. The shipped copies (``scenarios/scenario.schema.json``,
``scenarios/campaigns/campaign.schema.json``) are what the shipped TOML files point to with a
first line ``#:schema ./scenario.schema.json`` (``./campaign.schema.json``), the directive of
TOML language servers (Taplo, Even Better TOML), which then complete and check the keys while a
file is edited. ``--write`` rewrites the shipped copy (a test fails when it is stale).
"""

from __future__ import annotations

import json
import sys

from gtm_adaptive.commands._common import plain_text
from gtm_adaptive.errors import UserError

#: Document -> (what it is, where the shipped copy lives under the scenarios folder).
DOCUMENTS = {
    "scenario": ("a gtm-adaptive scenario file", "scenario.schema.json"),
    "campaign": ("a gtm-adaptive campaign file", "campaigns/campaign.schema.json"),
}


def schema_of(document: str) -> dict:
    """The JSON Schema of ``document`` (a name of :data:`DOCUMENTS`)."""
    from gtm_adaptive.parameters import json_schema

    if document == "scenario":
        from gtm_adaptive.scenario.tables import TOP

        return json_schema(TOP, "gtm-adaptive scenario", "gtm-adaptive/scenario.schema.json")
    if document == "campaign":
        from gtm_adaptive.campaign.keys import json_schema as campaign_schema

        return campaign_schema()
    raise UserError(f"schema: {document!r} is not a document; allowed: {', '.join(DOCUMENTS)}")


def schema_text(document: str) -> str:
    """The schema as the shipped file holds it (indented JSON, one newline at the end)."""
    return json.dumps(schema_of(document), indent=2, ensure_ascii=False) + "\n"


def shipped_path(document: str):
    from gtm_adaptive.paths import scenarios_dir

    return scenarios_dir() / DOCUMENTS[document][1]


def add_parser(sub) -> None:
    p = sub.add_parser("schema", help="print the JSON Schema of scenario or campaign files (for editors)",
                       description=plain_text(__doc__.split("\n\n")[0]))
    p.add_argument("document", nargs="?", default="scenario", choices=list(DOCUMENTS),
                   help="which file's schema (default: scenario)")
    p.add_argument("--write", action="store_true",
                   help="rewrite the shipped copy under the scenarios folder instead of printing")
    p.set_defaults(func=run)


def run(args) -> int:
    text = schema_text(args.document)
    if not args.write:
        sys.stdout.write(text)
        return 0
    path = shipped_path(args.document)
    try:
        if not path.exists() or path.read_text(encoding="utf-8") != text:
            path.write_text(text, encoding="utf-8")
            print(f"wrote {path}", file=sys.stderr)
    except OSError as exc:
        raise UserError(f"cannot write {path}: {exc.strerror or exc}") from None
    return 0
