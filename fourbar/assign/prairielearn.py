"""PrairieLearn questions: one question folder per problem set, its variants drawn by fourbar.

Written against PrairieLearn's documentation and code (``docs/question/server.md``: ``generate
(data)`` fills ``data["params"]`` and ``data["correct_answers"]``, random generators are seeded
with ``data["variant_seed"]``; ``apps/prairielearn/src/schemas/schemas/infoQuestion.json``:
``uuid``, ``type``, ``title``, ``topic`` required; ``elements/pl-number-input``: comparison
``relabs`` accepts ``|x - a| <= atol + rtol |a|`` (``np.allclose``), default rtol 1e-2;
``docs/clientServerFiles.md``: ``serverFilesCourse`` is on the Python path of ``server.py``).

The export is a course fragment::

    OUT/questions/fourbar/<set>-<class>/info.json      uuid derived from the set and class
    OUT/questions/fourbar/<set>-<class>/question.html  pl-number-input per question, figure
    OUT/questions/fourbar/<set>-<class>/server.py      generate(): calls pl_generate below
    OUT/serverFilesCourse/fourbar/...                  this package, so server.py imports it
    OUT/README-fourbar.md                              where each part goes in a course

Each answer is graded with ``rtol="0"`` and ``atol`` the sheets' absolute tolerance of that
variant's answer (``max(tol_abs, tol_rel |a|)``), so PrairieLearn accepts exactly what ``fourbar
grade`` accepts; angles are asked in [0°, 360°) and drawn clear of 0° and 360°
(`fourbar.assign.pool.seam_clear`). Variants are of the pool family (never a keyed
student's variant, `fourbar.assign.pool`).
"""

from __future__ import annotations

import html
import json
import os
import shutil
import tempfile
import uuid
from pathlib import Path

import fourbar
from fourbar.assign.figure import sheet_figure
from fourbar.assign.moodle import how_to_type, lms_given_lines, self_test
from fourbar.assign.pool import seeded_variant
from fourbar.assign.safety import check_not_published
from fourbar.assign.sets import ProblemSet, get_set, givens
from fourbar.errors import FourbarError

NAMESPACE = uuid.uuid5(uuid.NAMESPACE_URL, "https://fourbar.invalid/prairielearn")
"""The namespace of every question uuid (uuid5 of "fourbar/prairielearn"): the same set and class
always give the same uuid, so a re-export updates the question instead of adding one.
"""
MARKER = ".fourbar-prairielearn.json"


def qid(ps: ProblemSet, kind: str) -> str:
    """The question's folder under ``questions/`` (PrairieLearn's QID)."""
    return f"fourbar/{ps.name}-{kind}"


def question_uuid(ps: ProblemSet, kind: str) -> str:
    return str(uuid.uuid5(NAMESPACE, qid(ps, kind)))


def info_json(ps: ProblemSet, kind: str) -> str:
    info = {"uuid": question_uuid(ps, kind), "title": f"{ps.title} ({kind})",
            "topic": "Four-bar kinematics", "tags": ["fourbar", ps.name, kind],
            "type": "v3", "singleVariant": False}
    return json.dumps(info, indent=4, ensure_ascii=False) + "\n"


def question_html(ps: ProblemSet, kind: str) -> str:
    """The question template: the variant's givens, its figure and one ``pl-number-input`` per
    question with ``rtol="0"`` and the variant's absolute tolerance."""
    e = html.escape
    out = ["<pl-question-panel>",
           f"  <p><strong>{e(ps.title)}</strong></p>",
           "  {{#params.givens}}<p>{{.}}</p>{{/params.givens}}",
           '  <div class="fourbar-figure">{{{params.figure}}}</div>',
           "  <p><em>{{params.caption}}</em></p>",
           "</pl-question-panel>"]
    for n, q in enumerate(ps.questions, 1):
        suffix = f' suffix="{e(q.unit)}"' if q.unit else ""
        # the prompt in the question panel only; the input renders in every panel
        out += [f"<pl-question-panel><p>{n}. {{{{params.prompt.{q.name}}}}}</p>",
                f"<p><small>{e(how_to_type(q, 'prairielearn'))}</small></p>"
                "</pl-question-panel>",
                f'<pl-number-input answers-name="{q.name}" comparison="relabs" rtol="0" '
                f'atol="{{{{params.atol.{q.name}}}}}" label="{e(q.name)} ="{suffix} '
                'allow-complex="false" allow-fractions="false"></pl-number-input>']
    return "\n".join(out) + "\n"


SERVER_PY = '''\
"""PrairieLearn question {qid}: {title}, {kind} linkages.

Written by `fourbar assignment --export prairielearn` (fourbar {version}). generate() draws the
variant from PrairieLearn's variant seed; the answers and tolerances come from fourbar, which
this course ships in serverFilesCourse/fourbar (on the Python path of server.py).
"""

from fourbar.assign.prairielearn import pl_generate, pl_self_test

SET = {set!r}
KIND = {kind!r}


def generate(data):
    pl_generate(data, SET, KIND)


def fourbar_self_test(data):
    """The variant's key and two wrong answers per question (run by fourbar's test suite)."""
    return pl_self_test(data, SET, KIND)
'''


def server_py(ps: ProblemSet, kind: str) -> str:
    return SERVER_PY.format(qid=qid(ps, kind), title=ps.title, kind=kind, set=ps.name,
                            version=fourbar.__version__)


def pl_generate(data: dict, set_name: str, kind: str) -> None:
    """PrairieLearn's ``generate(data)``: the variant of ``data["variant_seed"]``, its givens,
    figure, prompts and absolute tolerances in ``data["params"]`` and its answers (from fourbar)
    in ``data["correct_answers"]``."""
    ps = get_set(set_name)
    params, w, answers, tols = seeded_variant(ps, kind, data["variant_seed"])
    svg, caption = sheet_figure(ps, w, answers, whose="the")
    g = givens(w.params)
    p = data.setdefault("params", {})
    p["fourbar"] = {"set": ps.name, "kind": kind, **{k: params[k] for k in (
        "links", "theta1", "mode", "omega1", "alpha1")}}
    p["givens"] = lms_given_lines(ps, w)
    p["figure"] = svg
    p["caption"] = caption
    p["prompt"] = {q.name: q.prompt.format(**g) + (f" [{q.unit}]" if q.unit else "")
                   for q in ps.questions}
    # a string of the shortest exact repr: mustache prints it as it is
    p["atol"] = {q.name: repr(tols[q.name]) for q in ps.questions}
    ca = data.setdefault("correct_answers", {})
    for q in ps.questions:
        ca[q.name] = answers[q.name]


def pl_self_test(data: dict, set_name: str, kind: str) -> dict:
    """For the variant of ``data["variant_seed"]``: per question the key (to be accepted) and
    two wrong answers (to be refused), as in `fourbar.assign.moodle.self_test`."""
    ps = get_set(set_name)
    _params, _w, answers, tols = seeded_variant(ps, kind, data["variant_seed"])
    return {q.name: self_test(q, answers[q.name], tols[q.name]) for q in ps.questions}


README = """\
# fourbar questions for PrairieLearn

Written by `fourbar assignment --export prairielearn` (fourbar {version}).

1. Copy `questions/fourbar/` into your course's `questions/` folder: each question is
   `questions/fourbar/<set>-<class>/` with `info.json`, `question.html` and `server.py`.
2. Copy `serverFilesCourse/fourbar/` into your course's `serverFilesCourse/`. PrairieLearn puts
   `serverFilesCourse` on the Python path of every `server.py`, so `import fourbar` works in the
   default Python image (fourbar needs only numpy, which it has). A course whose questions
   run in its own image can instead install fourbar {version} there (pip install of the
   book's wheel or of the source) and skip this folder.
3. Sync the course (Course > Sync) and add the questions to an assessment:
   `{{"id": "fourbar/velocity-crank-rocker"}}` in the zone's `questions` list.

Every variant is drawn by fourbar from PrairieLearn's variant seed; the answers are fourbar's
and are graded with the tolerances the sheets state (`rtol="0"`, `atol` = the absolute
tolerance of that variant's answer), not PrairieLearn's default relative tolerance of 1 %.
"""


def vendor_files() -> list[tuple[str, Path]]:
    """The files of the installed ``fourbar`` package to ship (``.py`` sources and package
    data, no caches): ``[(relative path, source)]``, sorted."""
    root = Path(fourbar.__file__).parent
    out = []
    for dirpath, dirs, names in os.walk(root):
        dirs[:] = sorted(d for d in dirs if d != "__pycache__" and not d.startswith("."))
        for n in sorted(names):
            if n.endswith((".pyc", ".pyo")) or n.startswith("."):
                continue
            src = Path(dirpath) / n
            out.append(((Path("fourbar") / src.relative_to(root)).as_posix(), src))
    return sorted(out)


def export_files(sets: list[ProblemSet], kind: str, vendor: bool = True) -> dict[str, bytes]:
    """Every file of the export: ``{relative path: bytes}`` (the same bytes for the same
    arguments and fourbar version)."""
    files: dict[str, bytes] = {}
    for ps in sets:
        base = f"questions/{qid(ps, kind)}"
        files[f"{base}/info.json"] = info_json(ps, kind).encode("utf-8")
        files[f"{base}/question.html"] = question_html(ps, kind).encode("utf-8")
        files[f"{base}/server.py"] = server_py(ps, kind).encode("utf-8")
    if vendor:
        for rel, src in vendor_files():
            files[f"serverFilesCourse/{rel}"] = src.read_bytes()
    files["README-fourbar.md"] = README.format(version=fourbar.__version__).encode("utf-8")
    manifest = {"tool": "fourbar assignment --export prairielearn", "files": sorted(files)}
    files[MARKER] = (json.dumps(manifest, indent=0) + "\n").encode("utf-8")
    return files


def write_export(files: dict[str, bytes], out: str | Path, force: bool = False) -> Path:
    """Write the export into the new directory ``out`` (or replace an earlier export there with
    ``force``), through a temporary directory renamed into place: nothing half-written."""
    p = Path(out)
    if not p.absolute().parent.is_dir():
        raise FourbarError(f"--out {out}: the parent directory does not exist")
    check_not_published(p)
    if p.exists() or p.is_symlink():
        if p.is_symlink() or not p.is_dir():
            raise FourbarError(f"--out {out}: exists and is not a directory")
        if any(p.iterdir()):
            if not force:
                raise FourbarError(f"--out {out}: directory exists and is not empty "
                                   "(pass --force to replace an earlier export)")
            if not (p / MARKER).is_file():
                raise FourbarError(f"--out {out}: not an earlier PrairieLearn export of "
                                   "fourbar; refusing to replace it")
    try:
        tmp = Path(tempfile.mkdtemp(prefix=f".{p.name}.tmp-", dir=p.absolute().parent))
    except OSError as exc:
        raise FourbarError(f"--out {out}: cannot write there ({exc.strerror})") from None
    try:
        for rel, data in files.items():
            f = tmp / rel
            f.parent.mkdir(parents=True, exist_ok=True)
            f.write_bytes(data)
        os.chmod(tmp, 0o755)
        if p.exists():
            old = Path(tempfile.mkdtemp(prefix=f".{p.name}.old-", dir=p.absolute().parent))
            os.rmdir(old)
            os.rename(p, old)
            try:
                os.rename(tmp, p)
            except BaseException:
                os.rename(old, p)
                raise
            shutil.rmtree(old, ignore_errors=True)
        else:
            os.rename(tmp, p)
    except OSError as exc:
        shutil.rmtree(tmp, ignore_errors=True)
        raise FourbarError(f"--out {out}: cannot write there ({exc.strerror})") from None
    except BaseException:
        shutil.rmtree(tmp, ignore_errors=True)
        raise
    return p
