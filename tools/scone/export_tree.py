#!/usr/bin/env python3
"""Export a git tree file by file: export_tree.py GIT_DIR COMMIT DEST.

Blobs the repository does not hold (a snapshot without its largest binary files) are left
out and listed in DEST/.missing, instead of failing as a checkout or `git archive` would."""
import os, subprocess, sys

git_dir, commit, dest = sys.argv[1:4]
tree = subprocess.run(["git", "-C", git_dir, "ls-tree", "-r", "-z", commit], check=True, capture_output=True).stdout
entries = []
for item in tree.split(b"\0"):
    if not item:
        continue
    meta, path = item.split(b"\t", 1)
    mode, kind, sha = meta.split()
    if kind == b"blob":
        entries.append((mode, sha, path.decode()))
cat = subprocess.Popen(["git", "-C", git_dir, "cat-file", "--batch"], stdin=subprocess.PIPE, stdout=subprocess.PIPE)
cat.stdin.write(b"".join(sha + b"\n" for _, sha, _ in entries))
cat.stdin.close()
missing = []
for mode, sha, path in entries:
    header = cat.stdout.readline().split()
    if len(header) < 3 or header[1] == b"missing":
        missing.append(path)
        continue
    data = cat.stdout.read(int(header[2]))
    cat.stdout.read(1)  # the newline after each object
    out = os.path.join(dest, path)
    os.makedirs(os.path.dirname(out), exist_ok=True)
    if mode == b"120000":
        os.symlink(data.decode(), out)
        continue
    with open(out, "wb") as f:
        f.write(data)
    if mode == b"100755":
        os.chmod(out, 0o755)
cat.wait()
os.makedirs(dest, exist_ok=True)
with open(os.path.join(dest, ".missing"), "w") as f:
    f.write("".join(p + "\n" for p in missing))
print(f"export_tree: {len(entries) - len(missing)} files of {commit[:8]} into {dest}; {len(missing)} absent from the snapshot (.missing)", file=sys.stderr)
