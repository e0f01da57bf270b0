#!/usr/bin/env bash
# Checks the tracked C++ sources against .clang-format; needs only git and clang-format
# (no build), and takes a few seconds.
#
#   scripts/check-format.sh           lists the files clang-format would change; exits 1 if any
#   scripts/check-format.sh --fix     rewrites them in place (clang-format -i)
#   scripts/check-format.sh --diff    prints what it would change, as a unified diff
#
# File arguments limit it to those files (anything but C++ sources is passed over), e.g.
# `scripts/check-format.sh --fix $(git diff --name-only --diff-filter=d)`. The files in
# `skip` below are never formatted (generated code). The config was measured with
# clang-format 14, the one scripts/install-deps.sh installs; another major version may
# format some constructs differently, so the script warns. CLANG_FORMAT picks the binary.
# Exit status: 0 all formatted, 1 some file differs, 2 bad usage or no clang-format.
set -euo pipefail
root="$(cd "$(dirname "$0")/.." && pwd)"

# Generated files and vendored code: not ours to format.
skip='^(third_party/|sim/src/sun_table\.cpp$)'

mode=check
files=()
for arg in "$@"; do
  case "$arg" in
    --fix) mode=fix ;;
    --diff) mode=diff ;;
    -h|--help) sed -n '2,14s/^# \{0,1\}//p' "$0"; exit 0 ;;
    -*) echo "check-format: unknown option '$arg' (expected --fix, --diff or file names)" >&2; exit 2 ;;
    *)
      if [ ! -f "$arg" ]; then
        echo "check-format: no file '$arg'" >&2
        exit 2
      fi
      files+=("$(realpath --relative-to="$root" "$arg")") ;;
  esac
done
cd "$root"

cf="${CLANG_FORMAT:-}"
if [ -z "$cf" ]; then
  for c in clang-format-14 clang-format; do
    if command -v "$c" >/dev/null 2>&1; then cf="$c"; break; fi
  done
fi
if [ -z "$cf" ] || ! command -v "$cf" >/dev/null 2>&1; then
  echo "check-format: clang-format not found (scripts/install-deps.sh installs it, or set CLANG_FORMAT)" >&2
  exit 2
fi
version="$("$cf" --version)"
major="$(sed -n 's/.*clang-format version \([0-9]*\).*/\1/p' <<<"$version")"
if [ "$major" != "14" ]; then
  echo "check-format: warning: $cf is version ${major:-unknown}; .clang-format was measured with 14" >&2
fi

# A key this clang-format does not know makes every file "differ"; say that instead.
if ! err="$("$cf" --style=file --dump-config 2>&1 >/dev/null)" || [ -n "$err" ]; then
  echo "$err" >&2
  echo "check-format: $cf cannot read .clang-format (it needs clang-format 14 or newer)" >&2
  exit 2
fi

# The tracked C++ files (or the ones named), minus the skipped ones.
if [ "${#files[@]}" -eq 0 ]; then
  mapfile -t files < <(git ls-files -- '*.h' '*.hpp' '*.cpp' '*.cc' | grep -Ev "$skip" || true)
else
  mapfile -t files < <(printf '%s\n' "${files[@]}" | grep -E '\.(h|hpp|cpp|cc)$' | grep -Ev "$skip" || true)
fi
if [ "${#files[@]}" -eq 0 ]; then
  echo "check-format: no C++ files to check"
  exit 0
fi

case "$mode" in
  fix)
    printf '%s\0' "${files[@]}" | xargs -0 "$cf" -i --style=file
    echo "check-format: formatted ${#files[@]} files with $cf (review with git diff)"
    exit 0
    ;;
  diff)
    status=0
    for f in "${files[@]}"; do
      if ! "$cf" --style=file "$f" | diff -u --label "a/$f" --label "b/$f" "$f" -; then status=1; fi
    done
    exit "$status"
    ;;
esac

# --dry-run --Werror prints "FILE:LINE:COL: error: code should be clang-formatted" for each
# spot it would change and goes on to the next file; the file names are what we list.
out="$(printf '%s\0' "${files[@]}" | xargs -0 "$cf" --dry-run --Werror --style=file 2>&1)" && rc=0 || rc=$?
bad="$(grep -E '^[^ :]+:[0-9]+:[0-9]+: error:' <<<"$out" | cut -d: -f1 | uniq -c || true)"
if [ "$rc" -eq 0 ] && [ -z "$bad" ]; then
  echo "check-format: all ${#files[@]} C++ files match .clang-format"
  exit 0
fi
if [ -z "$bad" ]; then
  # clang-format failed for another reason (a bad .clang-format, an unreadable file).
  echo "$out" >&2
  echo "check-format: $cf failed (exit $rc)" >&2
  exit 2
fi
n="$(wc -l <<<"$bad")"
echo "check-format: $n of ${#files[@]} files differ from .clang-format (count of spots, file):"
echo "$bad"
echo "Fix: scripts/check-format.sh --fix   (see the changes first: scripts/check-format.sh --diff)"
exit 1
