"""CTest urdf_path_shortcut_by_default: the JSON lines of one run with the default --smooth and one
with --smooth 0 (same scene, same seed), and the path file of the first run.

The default shortcuts (path_length < path_length_raw), --smooth 0 does not (equal), both runs plan
the same roadmap path (equal path_length_raw), and the path file records the first run's lengths."""
import json
import sys

lines = [json.loads(l) for l in open(sys.argv[1]) if l.strip()]
path = json.load(open(sys.argv[2]))
assert len(lines) == 2, lines
default, off = lines
assert default["solved"] and default["verified"], default
assert default["path_length"] < default["path_length_raw"], default
assert off["path_length"] == off["path_length_raw"], off
assert off["path_length_raw"] == default["path_length_raw"], (off, default)
assert path["path_length"] == default["path_length"], (path["path_length"], default)
assert path["path_length_raw"] == default["path_length_raw"], (path["path_length_raw"], default)
print(f"shortcut-ok: {default['path_length_raw']:.3f} -> {default['path_length']:.3f} rad")
