#!/usr/bin/python3
"""Runs the Python snippet of README.md's "Segment your own images" as written, with
"photo.jpg" replaced by the image given (ctest: examples/readme_python).

    PYTHONPATH=build/release/python /usr/bin/python3 examples/readme_test.py README.md IMAGE
"""
import contextlib
import io
import re
import sys

readme, image = sys.argv[1], sys.argv[2]
text = open(readme, encoding="utf-8").read()
section = text[text.index("## Segment your own images"):]
snippet = re.search(r"```python\n(.*?)```", section, re.S).group(1)
assert '"photo.jpg"' in snippet, snippet
out = io.StringIO()
with contextlib.redirect_stdout(out):
    exec(compile(snippet.replace('"photo.jpg"', repr(image)), "README.md", "exec"), {})
print(out.getvalue(), end="")
# It prints the number of regions, the lines' shape (N, 4) and the labels' shape (H, W).
match = re.fullmatch(r"(\d+) \((\d+), 4\) \((\d+), (\d+)\)\n", out.getvalue())
assert match, f"unexpected output: {out.getvalue()!r}"
regions, lines, height, width = map(int, match.groups())
assert regions >= 1 and lines >= 1, out.getvalue()
print(f"README snippet: {regions} regions, {lines} lines on a {width}x{height} image")
