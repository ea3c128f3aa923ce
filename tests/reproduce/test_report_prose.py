"""The report's prose comes from templates (gtm_adaptive.reproduce.prose) and reads as it did
when it was written in Python: for the committed run's numbers and for variants that take the
other branches of each sentence (tests/support/report_prose_cases.py)."""

import subprocess
import sys

import pytest
import report_prose_cases as cases

from gtm_adaptive.reproduce import prose

DOC = cases.results()
ALL = [(study, case) for study, by in cases.CASES.items() for case in by]


@pytest.mark.parametrize(("study", "case"), ALL)
def test_the_templates_write_the_sections_the_code_wrote(study, case):
    written = cases.section(study, case, DOC)
    assert written
    for part, text in written.items():
        assert text == cases.fixture(study, case, part).read_text(encoding="utf-8"), (study, case)


@pytest.mark.parametrize("study", list(cases.CASES))
def test_the_stored_numbers_give_the_stored_section(study):
    """Read back from results.json, a study's numbers give the section that run stored."""
    for part, text in cases.section(study, "stored", DOC).items():
        shown = "\n".join(x for x in text.split("\n") if not x.lstrip().startswith("!["))
        assert shown == DOC["sections"][cases.KEYS.get(study, study)][part]


def test_the_variants_take_other_branches():
    """Each variant writes a section of its own (else it tests nothing the stored one does)."""
    for study, by in cases.CASES.items():
        texts = [tuple(cases.section(study, case, DOC).values()) for case in by]
        assert len(set(texts)) == len(texts), study


def test_a_wrapped_paragraph_is_one_line_and_tables_and_lists_keep_theirs():
    text = ("### Head\n\nOne paragraph\n  wrapped.\n\n| a | b |\n|---|---|\n| 1 | 2 |\n\n"
            "- item one\n  goes on\n- item two\n![fig](f.png)\n")
    assert prose.unwrap(text) == ["### Head", "", "One paragraph wrapped.", "", "| a | b |",
                                  "|---|---|", "| 1 | 2 |", "", "- item one goes on",
                                  "- item two", "![fig](f.png)", ""]


def test_the_filters():
    assert prose.names([]) == ""
    assert prose.names(["a"]) == "a"
    assert prose.names(["a", "b"]) == "a and b"
    assert prose.names(["a", "b", "c"]) == "a, b and c"
    assert prose.quotient(1.0, 0.0) == "n/a"
    assert prose.quotient(1.0, 4.0) == "0.25"
    assert prose.quotient(float("nan"), 4.0) == "n/a"


def test_a_number_the_template_needs_and_is_not_given_is_an_error():
    import jinja2

    with pytest.raises(jinja2.UndefinedError):
        prose.render("disturbed_laws.md", figures={})


def test_the_command_line_does_not_import_jinja2():
    code = ("import sys\nfrom gtm_adaptive import cli\ntry:\n"
            "    cli.main(['reproduce', '--help'])\nexcept SystemExit:\n    pass\n"
            "print('jinja2' in sys.modules, file=sys.stderr)")
    out = subprocess.run([sys.executable, "-c", code], check=False, capture_output=True,
                         text=True)
    assert "usage" in out.stdout and out.stderr.strip() == "False", out.stderr


def test_a_line_of_statements_leaves_nothing_and_a_line_of_text_keeps_its_break():
    env = prose.environment()
    text = ("{% set xs = ['a', 'b'] %}\nwith {% for x in xs %}{{ x }} {% endfor %}\n"
            "and more\n{% if true %}\nshown\n{% endif %}\n")
    assert prose.unwrap(env.from_string(text).render()) == [
        "with a b and more shown", ""]
    assert env.from_string("{% for x in [1] %}{{ x }}{% endfor %}\nnext").render() == "1\nnext"


@pytest.mark.parametrize("quick", [False, True])
def test_the_whole_report_reads_as_it_did(quick):
    """The header, the checks and the headings (templates/report.md) around the stored
    sections give the report the code wrote."""
    name = f"report.{'quick' if quick else 'full'}.md"
    assert cases.report(quick, DOC) == (cases.FIXTURES / name).read_text(encoding="utf-8")


def test_a_slot_is_set_in_as_it_is_and_a_missing_one_is_an_error():
    lines = prose.render("report.md", slots={p: ["x", "y"] for p in
                                             ("summary", "criterion", "discussion", "figures",
                                              "beyond")},
                         quick=False, elapsed_s=1.0, workers=1, adjusted="a", fixed="f",
                         base=[], checks=[], beyond=True)
    assert lines[-3:] == ["y", "_Run time: 1 s._", ""]
    assert lines.count("x") == 5 and "x y" not in lines
    with pytest.raises(KeyError, match="summary"):
        prose.render("report.md", slots={}, quick=False, elapsed_s=1.0, workers=1,
                     adjusted="a", fixed="f", base=[], checks=[], beyond=True)


def test_no_number_is_named_as_a_dicts_method(monkeypatch):
    """In a template ``x.items`` is the dict's method, not the key "items": the numbers of
    every section avoid those names."""
    seen = []
    render = prose.render

    def spy(template, slots=None, **numbers):
        seen.append((template, numbers))
        return render(template, slots, **numbers)

    monkeypatch.setattr(prose, "render", spy)

    def keys(value):
        if isinstance(value, dict):
            for k, v in value.items():
                yield k
                yield from keys(v)
        elif isinstance(value, (list, tuple)):
            for v in value:
                yield from keys(v)

    for study, case in ALL:
        cases.section(study, case, DOC)
    assert {t for t, _ in seen} >= {f"{s}.md" for s in cases.CASES}
    methods = set(dir(dict))
    for template, numbers in seen:
        assert not methods & set(keys(numbers)), (template, methods & set(keys(numbers)))
