"""The public and the instructor edition of the book (``FOURBAR_EDITION``).

* Worked solutions (the ``fb-solution`` blocks and the steps of ``fourbar.assign``) are in the
  instructor edition only; both editions show every exercise with its answers folded.
* Every exercise of a lecture (a ``question`` admonition titled "Exercise ...", which holds the
  ``??? success "Answer"`` block) carries an instructor region with its worked solution; the
  instructor page is the public page plus those solutions, nothing more, nothing less.
* None of the per-student answers of a freshly generated assignment key appears anywhere in the
  public site (pages, search index, generated data).
* The switch itself: the instructor edition goes to ``site-instructor/`` by default, a bad value
  stops the build.
"""

from __future__ import annotations

import html
import json
import re
import subprocess
import sys
import textwrap
from html.parser import HTMLParser
from pathlib import Path

import pytest
from site_fixtures import (
    ROOT,
    BuiltSite,
    check_site,
    cold_site,
    directives,
    lecture_pages,
    shared_build,
)

from fourbar.assign.sets import SETS, exercise
from fourbar.assign.work import fmt

# a fixed seed of the strong, generated format
SEED = "fourbar-secret-v1-4ec5d59a585b99d542c05e08e61fdada3245978de910743d5333253142ee8908"
MD_SPECIAL = re.compile(r"[\\`*_\[\]#|!<>]")
TAG = re.compile(r"<[^>]+>")
SOLUTION_TAG = re.compile(r'<div\b[^>]*\bclass="[^"]*\bfb-solution\b')


@pytest.fixture(scope="session")
def built_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return cold_site(tmp_path_factory)


@pytest.fixture(scope="session")
def instructor_site(tmp_path_factory: pytest.TempPathFactory) -> BuiltSite:
    return shared_build(tmp_path_factory, "site-instructor", FOURBAR_EDITION="instructor",
                        FOURBAR_SITE_CACHE="0")


def _exercises() -> list[tuple[str, str]]:
    """(built page path relative to the site, set name) of every exercise directive."""
    found = []
    sources = [*(ROOT / "docs").rglob("*.md"), *(ROOT / "lectures").rglob("*.md")]
    for md in sorted(sources):
        rel = md.relative_to(ROOT / "docs" if md.is_relative_to(ROOT / "docs") else ROOT)
        for _, _, d in directives.iter_directives(md.read_text(encoding="utf-8"), str(rel)):
            if d.kind == "exercise":
                stem = rel.with_suffix("")
                page = (stem.parent if stem.name == "index" else stem) / "index.html"
                found.append((page.as_posix(), directives.exercise_args(d.args)[0]))
    return found


def _text(page: Path) -> str:
    """A page's visible text (tags dropped, entities decoded)."""
    return html.unescape(TAG.sub(" ", page.read_text(encoding="utf-8")))


def _fragments(step: str) -> list[str]:
    """Pieces of a worked step long enough to be specific, free of Markdown escapes."""
    return [p.strip() for p in MD_SPECIAL.split(step) if len(p.strip()) >= 25]


@pytest.mark.slow
def test_worked_solutions_only_in_the_instructor_edition(built_site, instructor_site):
    found = _exercises()
    assert found, "no fourbar:exercise directive in the book"
    assert {s for _, s in found} == set(SETS), "every problem set has an exercise in the book"
    public_pages = sorted(built_site.path.rglob("*.html"))
    public_text = "\n".join(_text(p) for p in public_pages)
    assert not any(SOLUTION_TAG.search(p.read_text(encoding="utf-8")) for p in public_pages)
    for page, name in found:
        pub = (built_site.path / page).read_text(encoding="utf-8")
        ins = (instructor_site.path / page).read_text(encoding="utf-8")
        for edition in (pub, ins):  # both: the exercise, its answers behind a click
            assert f'id="exercise-{name}"' in edition
            block = edition[edition.index(f'id="exercise-{name}"'):]
            assert re.search(r'<details class="success">\s*<summary>Answers</summary>', block)
        assert f'id="exercise-{name}"' in ins and SOLUTION_TAG.search(ins)
        steps = [f for step in exercise(name)["steps"] for f in _fragments(step)]
        assert steps, name
        ins_text = _text(instructor_site.path / page)
        for fragment in steps:
            assert fragment in ins_text, (page, fragment)
            assert fragment not in public_text, (page, fragment)


# --- the lectures' own exercises: a worked solution in an instructor region each ----------

EXERCISE = re.compile(
    r'^(?P<indent>[ \t]*)[!?]{3}\+?[ \t]+question[ \t]+"(?P<title>Exercise[^"]*)"')
ANSWER = re.compile(r'^[ \t]*\?{3}\+?[ \t]+success[ \t]+"Answers?"')
REGION_START = re.compile(r"^[ \t]*<!--\s*fourbar:instructor\s*-->[ \t]*$")


def _indent(line: str) -> int:
    return len(line) - len(line.lstrip())


def _lecture_exercises(text: str) -> tuple[list[tuple[int, str, bool]], list[int]]:
    """([(line, title, has an instructor region)] for every exercise admonition, [lines of
    answer blocks outside every exercise]) of a lecture's Markdown (code blocks skipped)."""
    lines = text.split("\n")
    in_code = directives._code_mask(lines)
    exercises, covered = [], set()
    for i, line in enumerate(lines):
        m = EXERCISE.match(line)
        if in_code[i] or not m:
            continue
        j = i + 1
        while j < len(lines) and (not lines[j].strip() or _indent(lines[j]) > len(m["indent"])):
            j += 1
        covered.update(range(i, j))
        region = any(REGION_START.match(lines[k]) and not in_code[k] for k in range(i + 1, j))
        exercises.append((i + 1, m["title"], region))
    stray = [i + 1 for i, line in enumerate(lines)
             if ANSWER.match(line) and not in_code[i] and i not in covered]
    return exercises, stray


def test_every_lecture_exercise_has_a_worked_solution_region():
    """Source check (fast): each lecture's exercise admonitions, and the answer blocks in them."""
    missing, stray, total = [], [], 0
    for md in sorted((ROOT / "lectures").rglob("*.md")):
        exercises, loose = _lecture_exercises(md.read_text(encoding="utf-8"))
        total += len(exercises)
        name = md.relative_to(ROOT).as_posix()
        missing += [f"{name}:{line}: {title}" for line, title, ok in exercises if not ok]
        stray += [f"{name}:{line}" for line in loose]
    assert total >= 20, total  # the parser finds the book's exercises
    assert missing == [], "exercises without <!-- fourbar:instructor --> ... <!-- fourbar:end -->"
    assert stray == [], "answer blocks outside any 'Exercise' question admonition"


def test_the_exercise_parser():
    text = textwrap.dedent("""\
        !!! question "Exercise 1.1: a"
            Q.

            ??? success "Answer"
                A.

            <!-- fourbar:instructor -->
            ??? example "Worked solution"
                W.
            <!-- fourbar:end -->

        !!! question "Exercise 1.2"
            Q.

            ??? success "Answer"
                A.

        <!-- fourbar:instructor -->
        Outside the exercise.
        <!-- fourbar:end -->

        ??? success "Answer"
            Loose.
        ```markdown
        !!! question "Exercise 9.9"
        ```
        """)
    exercises, stray = _lecture_exercises(text)
    assert exercises == [(1, "Exercise 1.1: a", True), (12, "Exercise 1.2", False)]
    assert stray == [22]


class _Article(HTMLParser):
    """The text of a page's article, without the subtrees whose class has ``fb-solution``;
    also the text of each such subtree and, for every "Exercise" admonition, whether it holds
    a worked solution of an instructor region (``fb-worked``)."""

    VOID = {"area", "base", "br", "col", "embed", "hr", "img", "input", "link", "meta",
            "source", "track", "wbr"}

    def __init__(self) -> None:
        super().__init__(convert_charrefs=True)
        self.stack: list[tuple[str, set[str]]] = []
        self.in_article = False
        self.text: list[str] = []
        self.solutions: list[list[str]] = []
        self.exercises: list[dict] = []  # {"title": str, "worked": bool, "depth": int}
        self._title: dict | None = None

    def _classes(self, attrs) -> set[str]:
        return set((dict(attrs).get("class") or "").split())

    def handle_starttag(self, tag, attrs):
        if tag == "article":
            self.in_article = True
        if not self.in_article or tag in self.VOID:
            return
        classes = self._classes(attrs)
        if "fb-solution" in classes and not self._solution_depth():
            self.solutions.append([])
        if "fb-worked" in classes:
            for ex in self.exercises:
                if ex["open"]:
                    ex["worked"] = True
        if "admonition" in classes and "question" in classes:
            self.exercises.append({"title": "", "worked": False, "depth": len(self.stack),
                                   "open": True})
        if "admonition-title" in classes and self.exercises and self.exercises[-1]["open"]:
            self._title = self.exercises[-1]
        self.stack.append((tag, classes))

    def _solution_depth(self) -> bool:
        return any("fb-solution" in c for _, c in self.stack)

    def handle_endtag(self, tag):
        if tag == "article":
            self.in_article = False
        if not self.in_article or tag in self.VOID or not self.stack:
            return
        while self.stack:
            t, classes = self.stack.pop()
            if "admonition-title" in classes:
                self._title = None
            for ex in self.exercises:
                if ex["open"] and ex["depth"] == len(self.stack):
                    ex["open"] = False
            if t == tag:
                break

    def handle_data(self, data):
        if not self.in_article:
            return
        if self._title is not None:
            self._title["title"] += data
        if self._solution_depth():
            self.solutions[-1].append(data)
        else:
            self.text.append(data)


def _article(page: Path) -> _Article:
    parser = _Article()
    parser.feed(page.read_text(encoding="utf-8"))
    parser.close()
    return parser


def _words(parts: list[str]) -> str:
    return " ".join(" ".join(parts).split())


@pytest.mark.slow
def test_lecture_exercises_get_worked_solutions_only_in_the_instructor_edition(
        built_site, instructor_site):
    total = 0
    for pub_page, ins_page in zip(lecture_pages(built_site.path),
                                  lecture_pages(instructor_site.path), strict=True):
        name = pub_page.relative_to(built_site.path).as_posix()
        pub, ins = _article(pub_page), _article(ins_page)
        exercises = [e for e in ins.exercises if e["title"].strip().startswith("Exercise")]
        total += len(exercises)
        assert [e["title"] for e in exercises] == [
            e["title"] for e in pub.exercises if e["title"].strip().startswith("Exercise")], name
        assert all(e["worked"] for e in exercises), (name, [e["title"] for e in exercises
                                                            if not e["worked"]])
        assert not any(e["worked"] for e in pub.exercises), name
        assert not SOLUTION_TAG.search(pub_page.read_text(encoding="utf-8")), name
        # the instructor page is the public page plus its solutions, nothing else
        assert _words(ins.text) == _words(pub.text), name
        public_text = _words(pub.text)
        for sol in ins.solutions:
            assert _words(sol) and _words(sol) not in public_text, name
        assert not pub.solutions, name
    assert total >= 20, total


@pytest.mark.slow
def test_instructor_edition_builds_clean(instructor_site):
    assert "WARNING" not in instructor_site.log
    assert check_site(instructor_site.path) == []
    in_lectures = [p for p, _ in _exercises() if p.startswith("lectures/")]
    pack = (instructor_site.path / "print" / "index.html").read_text(encoding="utf-8")
    assert pack.count('class="fb-solution"') == len(in_lectures)  # the pack has the solutions


@pytest.mark.slow
def test_instructor_edition_is_marked(built_site, instructor_site):
    for site, marked in ((built_site.path, False), (instructor_site.path, True)):
        home = (site / "index.html").read_text(encoding="utf-8")
        assert ("Instructor edition" in home) is marked
        assert ('name="robots" content="noindex' in home) is marked


def _significant(text: str) -> int:
    return len(text.replace("-", "").replace(".", "").lstrip("0"))


def _key_numbers(tmp_path: Path) -> set[str]:
    """Per-student answers of a fresh assignment of every set, as the key prints them, except
    the book's own (default) answers and numbers too short to be specific."""
    from fourbar.cli import main

    defaults = {fmt(q["answer"]) for name in SETS for q in exercise(name)["questions"]}
    numbers: set[str] = set()
    for name in SETS:
        out = tmp_path / name
        rc = main(["assignment", "--count", "5", "--seed", SEED, "--set", name, "--out",
                   str(out), "--no-progress"])
        assert rc == 0
        key = json.loads((out / "key" / "answers.json").read_text(encoding="utf-8"))
        solutions = (out / "key" / "solutions.md").read_text(encoding="utf-8")
        assert len(key) == 5
        for entry in key:
            for value in entry["answers"].values():
                text = fmt(value)
                assert text in solutions  # formatted as the key formats it
                if text not in defaults and _significant(text) >= 6:
                    numbers.add(text)
    return numbers


@pytest.mark.slow
def test_no_assignment_key_number_in_the_public_site(built_site, tmp_path):
    numbers = _key_numbers(tmp_path)
    assert len(numbers) >= 20, sorted(numbers)  # the scan has something to find
    pattern = re.compile(
        r"(?<![\d.])(?:" + "|".join(re.escape(n) for n in sorted(numbers)) + r")(?!\d)")
    files = [p for p in sorted(built_site.path.rglob("*"))
             if p.suffix in (".html", ".json", ".xml", ".svg", ".txt", ".md")]
    assert any(p.name == "search_index.json" for p in files)
    hits = []
    for path in files:
        for m in pattern.finditer(path.read_text(encoding="utf-8", errors="replace")):
            hits.append(f"{path.relative_to(built_site.path)}: {m.group(0)}")
    assert hits == []


# --- the switch itself (a tiny book, about a second per build) ---------------------------


def _tiny_book(tmp_path: Path) -> Path:
    (tmp_path / "docs").mkdir()
    (tmp_path / "lectures").mkdir()
    (tmp_path / "docs" / "index.md").write_text("# Home\n")
    (tmp_path / "lectures" / "x.md").write_text("# X\n\nText.\n")
    hooks = ROOT / "scripts" / "site" / "hooks.py"
    (tmp_path / "mkdocs.yml").write_text(textwrap.dedent(f"""\
        site_name: t
        hooks: [{hooks}]
        nav: [index.md, lectures/x.md]
        """))
    return tmp_path


def _mkdocs(book: Path, edition: str) -> subprocess.CompletedProcess[str]:
    env = {"PATH": "/usr/bin:/bin", "FOURBAR_EDITION": edition, "FOURBAR_SITE_CACHE": "0",
           "NO_MKDOCS_2_WARNING": "1", "HOME": str(book)}
    return subprocess.run([sys.executable, "-m", "mkdocs", "build", "--strict"], cwd=book,
                          env=env, capture_output=True, text=True, timeout=120, check=False)


def test_instructor_edition_goes_to_its_own_directory(tmp_path):
    book = _tiny_book(tmp_path)
    proc = _mkdocs(book, "instructor")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (book / "site-instructor" / "index.html").is_file()
    assert not (book / "site").exists()
    assert "(instructor edition)" in (book / "site-instructor" / "index.html").read_text()
    proc = _mkdocs(book, "public")
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert (book / "site" / "index.html").is_file()


def test_a_bad_edition_stops_the_build(tmp_path):
    proc = _mkdocs(_tiny_book(tmp_path), "teacher")
    assert proc.returncode != 0
    assert "FOURBAR_EDITION must be 'public' or 'instructor', got 'teacher'" in proc.stderr
