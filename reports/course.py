"""Build the course: execute the lesson notebooks, export them to offline HTML and one PDF handout.

``python -m elevib.reports.course --out build/course`` (``make course``) writes::

    build/course/index.html             the lessons and their solutions, linked
    build/course/NN-name.html           one page per notebook (images embedded: opens offline)
    build/course/notebooks/*.ipynb      the executed notebooks (open them in Jupyter)
    build/course/figures/               the drawings and mode animations the lessons show
    build/course/course.json            the numbers the lessons state (reports.lessons)
    build/course/course.pdf             the handout: every lesson, printed by headless Chromium

The lesson sources are jupytext Markdown notebooks in ``templates/course/`` (plain text in git).
Each is converted with jupytext and executed with nbclient on a kernel whose command is *this*
interpreter (a kernel spec written into a temporary folder: nothing is registered anywhere).  A
cell that raises stops the build (exit status 1) naming the notebook and the cell.

The HTML is written here from the executed notebook JSON, not by nbconvert: the pages need only
Markdown (markdown-it-py), code, text and PNG outputs and SymPy's MathML
(``reports.lessons.Math``); a small writer keeps the course extra light (nbconvert would bring
its own template stack, pandoc for some paths, and CDN-loaded MathJax by default), and every page
is one self-contained file.
"""

from __future__ import annotations

import argparse
import base64
import html
import json
import re
import subprocess
import sys
import tempfile
import time
from importlib import resources
from pathlib import Path

from elevib.reports.io import write_json, write_text

PACKAGE = "elevib.templates.course"
KERNEL_NAME = "elevib-course"


def lesson_sources() -> list[tuple[str, str]]:
    """``(stem, text)`` of every lesson source, in file-name order."""
    root = resources.files(PACKAGE)
    items = sorted(
        (p.name[:-3], p.read_text(encoding="utf-8"))
        for p in root.iterdir()
        if p.name.endswith(".md") and p.name[:2].isdigit()
    )
    return items


def stylesheet() -> str:
    """The CSS of every page."""
    return resources.files(PACKAGE).joinpath("course.css").read_text(encoding="utf-8")


def _kernel_spec_dir(root: Path) -> Path:
    """Write a kernel spec that starts ``sys.executable -m ipykernel_launcher`` under ``root``."""
    d = root / KERNEL_NAME
    d.mkdir(parents=True, exist_ok=True)
    spec = {
        "argv": [sys.executable, "-m", "ipykernel_launcher", "-f", "{connection_file}"],
        "display_name": "elevib (project venv)",
        "language": "python",
    }
    (d / "kernel.json").write_text(json.dumps(spec), encoding="utf-8")
    return root


def execute(text: str, cwd: Path, kernels: Path, timeout: float = 600.0):
    """Convert a jupytext Markdown notebook and execute it in ``cwd``; returns the notebook."""
    import jupytext
    from jupyter_client.kernelspec import KernelSpecManager
    from jupyter_client.manager import KernelManager
    from nbclient import NotebookClient

    nb = jupytext.reads(text, fmt="md")
    ksm = KernelSpecManager(kernel_dirs=[str(kernels)])
    km = KernelManager(kernel_name=KERNEL_NAME, kernel_spec_manager=ksm)
    client = NotebookClient(
        nb,
        km=km,
        timeout=timeout,
        kernel_name=KERNEL_NAME,
        resources={"metadata": {"path": str(cwd)}},
    )
    client.execute()
    return nb


# --- the HTML writer ------------------------------------------------------------------------------


def _markdown():
    from markdown_it import MarkdownIt

    return MarkdownIt("commonmark", {"html": True}).enable("table")


def _embed_images(page: str, folder: Path) -> str:
    """Replace ``src="figures/..."`` by data URIs, so that a page is one file."""
    mime = {".png": "image/png", ".gif": "image/gif", ".svg": "image/svg+xml"}

    def sub(m: re.Match) -> str:
        path = folder / m.group(1)
        data = base64.b64encode(path.read_bytes()).decode("ascii")
        return f'src="data:{mime[path.suffix]};base64,{data}"'

    return re.sub(r'src="(figures/[^"]+)"', sub, page)


def _output_html(out: dict) -> str:
    kind = out.get("output_type")
    if kind == "stream":
        return f'<pre class="out">{html.escape("".join(out["text"]))}</pre>'
    if kind == "error":
        tb = "\n".join(out.get("traceback", []))
        tb = re.sub(r"\x1b\[[0-9;]*m", "", tb)
        return f'<pre class="error">{html.escape(tb)}</pre>'
    data = out.get("data", {})
    if "text/html" in data:
        return f'<div class="out">{"".join(data["text/html"])}</div>'
    if "image/png" in data:
        png = "".join(data["image/png"]).replace("\n", "")
        return f'<img class="out" alt="figure" src="data:image/png;base64,{png}">'
    if "text/plain" in data:
        return f'<pre class="out">{html.escape("".join(data["text/plain"]))}</pre>'
    return ""


def notebook_body(nb) -> str:
    """The HTML of the cells of an executed notebook (code shown unless tagged ``hide-input``)."""
    md = _markdown()
    parts = []
    for cell in nb.cells:
        src = cell.source if isinstance(cell.source, str) else "".join(cell.source)
        if cell.cell_type == "markdown":
            parts.append(f'<div class="md">{md.render(src)}</div>')
        elif cell.cell_type == "code":
            tags = cell.get("metadata", {}).get("tags", [])
            block = []
            if "hide-input" not in tags and src.strip():
                block.append(f'<pre class="code"><code>{html.escape(src)}</code></pre>')
            if "hide-output" not in tags:
                block += [_output_html(o) for o in cell.get("outputs", [])]
            parts.append('<div class="cell">' + "".join(block) + "</div>")
    return "\n".join(parts)


def page(title: str, body: str, nav: str = "") -> str:
    """A complete HTML page (inline CSS, nothing remote)."""
    return (
        '<!DOCTYPE html>\n<html lang="en">\n<head>\n<meta charset="utf-8">\n'
        f"<title>{html.escape(title)}</title>\n<style>\n{stylesheet()}</style>\n</head>\n"
        f"<body>\n{nav}<main>\n{body}\n</main>\n</body>\n</html>\n"
    )


def _title(nb, stem: str) -> str:
    for cell in nb.cells:
        if cell.cell_type == "markdown":
            for line in cell.source.splitlines():
                if line.startswith("# "):
                    return line[2:].strip()
    return stem


def print_pdf(html_path: Path, pdf_path: Path, timeout: float = 120.0) -> Path:
    """Print ``html_path`` to ``pdf_path`` with headless Chromium, offline (check_html's flags)."""
    from elevib.reports.check_html import FLAGS, find_chromium

    chromium = find_chromium()
    if chromium is None:
        raise RuntimeError("no chromium found (apt-get install chromium): the PDF needs it")
    pdf_path.parent.mkdir(parents=True, exist_ok=True)
    tmp = pdf_path.with_name(f".{pdf_path.name}.tmp")
    with tempfile.TemporaryDirectory() as profile:
        subprocess.run(
            [
                chromium,
                *FLAGS,
                f"--user-data-dir={profile}",
                "--no-pdf-header-footer",
                f"--print-to-pdf={tmp.resolve()}",
                html_path.resolve().as_uri(),
            ],
            capture_output=True,
            text=True,
            timeout=timeout,
            check=True,
        )
    data = tmp.read_bytes()
    if not data.startswith(b"%PDF") or not re.search(rb"/Type\s*/Page\b", data):
        tmp.unlink(missing_ok=True)
        raise RuntimeError(f"{pdf_path}: Chromium wrote no PDF pages")
    tmp.replace(pdf_path)
    return pdf_path


def build(out: Path, only: list[str] | None = None, pdf: bool = True) -> dict[str, float]:
    """Build the whole course into ``out``; returns the seconds each step took."""
    from elevib.reports import drawings, lessons

    out = Path(out)
    times: dict[str, float] = {}
    t = time.perf_counter()
    write_json(out / "course.json", lessons.course_numbers())
    drawings.write_course_figures(out / "figures")
    times["numbers and drawings"] = time.perf_counter() - t

    sources = [(s, txt) for s, txt in lesson_sources() if not only or s in only]
    pages: list[tuple[str, str, str]] = []  # (stem, title, body)
    with tempfile.TemporaryDirectory() as kdir:
        kernels = _kernel_spec_dir(Path(kdir))
        for stem, text in sources:
            t = time.perf_counter()
            try:
                nb = execute(text, out, kernels)
            except Exception as exc:  # CellExecutionError and kernel failures
                msg = re.sub(r"\x1b\[[0-9;]*m", "", str(exc)).strip().splitlines()
                raise RuntimeError(f"{stem}: a cell failed: {' | '.join(msg[-3:])}") from exc
            import nbformat

            write_text(out / "notebooks" / f"{stem}.ipynb", nbformat.writes(nb) + "\n")
            write_text(out / "notebooks" / f"{stem}.md", text)
            pages.append((stem, _title(nb, stem), notebook_body(nb)))
            times[stem] = time.perf_counter() - t
            print(f"course: {stem}: {times[stem]:.1f} s", file=sys.stderr)

    t = time.perf_counter()
    nav = '<nav><a href="index.html">Course index</a></nav>\n'
    for stem, title, body in pages:
        write_text(out / f"{stem}.html", _embed_images(page(title, body, nav), out))
    rows = []
    for stem, title, _ in pages:
        if stem.endswith("-solutions"):
            continue
        sol = f"{stem}-solutions"
        link = f' · <a href="{sol}.html">solutions</a>' if any(s == sol for s, *_ in pages) else ""
        rows.append(f'<li><a href="{stem}.html">{html.escape(title)}</a>{link}</li>')
    index = (
        "<h1>Vibrations of a high-speed elevator: a course</h1>\n"
        "<p>Lessons built on one model of D. Song et al., J. Mech. Sci. Technol. 37 (2023) "
        "643-653, executed at build time. Numbers: <code>course.json</code>; printable "
        'handout: <a href="course.pdf">course.pdf</a>.</p>\n<ol>\n' + "\n".join(rows) + "\n</ol>"
    )
    write_text(out / "index.html", page("Course index", index))
    handout = "\n".join(
        f'<section class="lesson">{body}</section>'
        for stem, _, body in pages
        if not stem.endswith("-solutions")
    )
    handout_path = write_text(
        out / "handout.html", _embed_images(page("Course handout", handout), out)
    )
    times["html"] = time.perf_counter() - t
    if pdf:
        t = time.perf_counter()
        print_pdf(handout_path, out / "course.pdf")
        times["pdf"] = time.perf_counter() - t
    return times


def main(argv: list[str] | None = None) -> int:
    """Command line: ``python -m elevib.reports.course --out build/course [--only NN-name ...]``."""
    ap = argparse.ArgumentParser(prog="python -m elevib.reports.course", description=__doc__)
    ap.add_argument("--out", type=Path, default=Path("build/course"))
    ap.add_argument("--only", nargs="*", help="build only these notebooks (file stems)")
    ap.add_argument("--no-pdf", action="store_true", help="skip the PDF handout")
    args = ap.parse_args(argv)
    if args.only:
        known = {s for s, _ in lesson_sources()}
        bad = sorted(set(args.only) - known)
        if bad:
            print(f"course: error: --only {' '.join(bad)}: not a lesson", file=sys.stderr)
            return 2
    t = time.perf_counter()
    try:
        build(args.out, args.only, pdf=not args.no_pdf)
    except (RuntimeError, subprocess.CalledProcessError) as exc:
        print(f"course: error: {exc}", file=sys.stderr)
        return 1
    print(f"course: built {args.out} in {time.perf_counter() - t:.1f} s", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())

__all__ = ["build", "execute", "lesson_sources", "notebook_body", "page", "print_pdf"]
