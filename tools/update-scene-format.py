#!/usr/bin/env python3
"""Puts `haze plugins --markdown` between the plugin-table markers of
docs/scene-format.md (the test PluginTable.SceneFormatDocumentCarriesTheTable checks
they agree). Usage: tools/update-scene-format.py [HAZE_BINARY] (default build/haze)."""
import pathlib
import subprocess
import sys

root = pathlib.Path(__file__).resolve().parent.parent
haze = sys.argv[1] if len(sys.argv) > 1 else str(root / "build" / "haze")
table = subprocess.run([haze, "plugins", "--markdown"], capture_output=True, text=True,
                       check=True).stdout
doc_path = root / "docs" / "scene-format.md"
doc = doc_path.read_text()
begin, end = "<!-- plugins:begin (haze plugins --markdown) -->\n", "<!-- plugins:end -->"
a, b = doc.find(begin), doc.find(end)
if a < 0 or b < a:
    sys.exit("update-scene-format.py: the markers are missing from docs/scene-format.md")
doc_path.write_text(doc[:a + len(begin)] + table + doc[b:])
