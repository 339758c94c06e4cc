#!/usr/bin/env bash
# Formats the package's C++ sources with LAMMPS's own clang-format configuration (the
# .clang-format of the fetched LAMMPS tree's src/), as doc/src/Modify_style.rst asks of new
# files.  Usage: bash tools/format.sh          reformat in place
#                bash tools/format.sh --check  list the files that would change; exit 1 if any
set -euo pipefail
root=$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)
command -v clang-format > /dev/null || { echo "format.sh: clang-format is not installed (Debian: apt-get install clang-format)" >&2; exit 2; }
lammps=$(bash "$root/tools/fetch-lammps.sh")
style="file:$lammps/src/.clang-format"
changed=0
while IFS= read -r -d '' file; do
  if [ "${1:-}" = "--check" ]; then
    if ! clang-format --style="$style" "$file" | cmp -s - "$file"; then
      echo "${file#"$root"/}"
      changed=1
    fi
  else
    clang-format --style="$style" -i "$file"
  fi
done < <(find "$root/src" -name '*.cpp' -print0 -o -name '*.h' -print0)
exit $changed
