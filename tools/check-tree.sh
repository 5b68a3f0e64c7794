#!/usr/bin/env bash
# Repository hygiene of the tracked tree: no file over 5 MB, no core dump, ELF or other binary
# (there are no binary fixtures), every C/C++ file formatted by .clang-format within its
# 120 columns. Exit 1 with one line per offending file.
set -euo pipefail
cd "$(dirname "$0")/.."

limit_bytes=$((5 * 1024 * 1024))
failed=0

while IFS= read -r -d '' f; do
  [ -f "$f" ] || continue
  size=$(stat -c %s "$f")
  if [ "$size" -gt "$limit_bytes" ]; then
    echo "check-tree: $f: $size bytes, over the 5 MB limit"
    failed=1
  fi
  base=$(basename "$f")
  case "$base" in
    core | core.* | vgcore.*)
      echo "check-tree: $f: core dump tracked"
      failed=1
      continue
      ;;
  esac
  mime=$(file --brief --mime "$f")
  case "$mime" in
    *charset=binary*)
      if [ "$size" -gt 0 ]; then
        echo "check-tree: $f: binary file tracked ($mime)"
        failed=1
      fi
      ;;
  esac
done < <(git ls-files -z)

mapfile -d '' sources < <(git ls-files -z '*.cpp' '*.hpp' '*.h' '*.c' '*.cc')
for f in "${sources[@]}"; do
  if ! clang-format --dry-run -Werror "$f" >/dev/null 2>&1; then
    echo "check-tree: $f: differs from .clang-format (run clang-format -i $f)"
    failed=1
  fi
  if awk 'length($0) > 120 { exit 1 }' "$f"; then :; else
    echo "check-tree: $f: line over 120 columns"
    failed=1
  fi
done

if [ "$failed" -ne 0 ]; then
  exit 1
fi
echo "check-tree: ${#sources[@]} C/C++ files formatted, no large, core or binary file tracked"
