#!/usr/bin/env bash
# The README's commands as written: every line of its ```sh and ```bash blocks is run here,
# or skipped with the reason printed. A command synopsis (ribrender, ribtool, ribfarm,
# thesis-scene with [OPTIONS] and PLACEHOLDERS) runs as `PROGRAM [SUBCOMMAND] --help`, which
# must exit 0 and list every option the line shows. A benchmark line is not run (minutes) but
# its program must be built where the line says, under the build directory.
#   readme_commands.sh README.md BUILD_DIR
set -uo pipefail
readme=$1
build=$2
declare -A bin=(
  [ribrender]=$build/renderer/ribrender/ribrender
  [ribtool]=$build/client/ribtool/ribtool
  [ribfarm]=$build/client/ribfarm/ribfarm
  [thesis-scene]=$build/scenes/thesis/thesis-scene
)
failures=0 ran=0 skipped=0
fail() { echo "FAIL README.md:$1: $2"; failures=$((failures + 1)); }
skip() { echo "skip README.md:$1: $2"; skipped=$((skipped + 1)); }

# The options in `help` (CLI11's "-o,--output TEXT" lines), one per line.
has_option() { grep -qE -- "(^|[^a-zA-Z0-9-])$2([^a-zA-Z0-9-]|\$)" <<<"$1"; }

check_synopsis() {  # line number, command text
  local n=$1 text=$2 program sub help all
  program=${text%% *}
  local path=${bin[$program]}
  if [[ ! -x $path ]]; then fail "$n" "$program is not built at $path"; return; fi
  all=$("$path" --help 2>&1) || { fail "$n" "$program --help exits $?"; return; }
  # Subcommands: the lower-case words outside [...], after the program name.
  local bare subs=()
  bare=$(sed -E 's/\[[^]]*\]//g' <<<"${text#"$program"}")
  for word in $(tr '|' ' ' <<<"$bare"); do
    [[ $word =~ ^[a-z][a-z-]*$ ]] && subs+=("$word")
  done
  local main=$all
  for sub in "${subs[@]}"; do
    # CLI11 takes an unknown word for an argument and shows the program's help: the word must
    # be among the subcommands that help lists.
    grep -qE "^[[:space:]]+$sub([[:space:]]|\$)" <<<"$main" || { fail "$n" "$program: no subcommand $sub"; continue; }
    help=$("$path" "$sub" --help 2>&1) || { fail "$n" "$program $sub --help exits $?"; continue; }
    all+=$'\n'$help
  done
  for option in $(grep -oE -- '(^|[ [|])--?[a-zA-Z][a-zA-Z0-9-]*' <<<"$text" | sed -E 's/^[ [|]//'); do
    has_option "$all" "$option" || fail "$n" "$program${subs:+ ${subs[*]}}: no option $option in --help"
  done
  ran=$((ran + 1))
}

n=0 inblock=0
while IFS= read -r line || [[ -n $line ]]; do
  n=$((n + 1))
  if ((inblock == 0)); then
    [[ $line =~ ^[[:space:]]*\`\`\`(sh|bash)[[:space:]]*$ ]] && inblock=1
    continue
  fi
  if [[ $line =~ ^[[:space:]]*\`\`\`[[:space:]]*$ ]]; then
    inblock=0
    continue
  fi
  command=$(sed -E 's/[[:space:]]+#[[:space:]].*$//; s/^[[:space:]]+//; s/[[:space:]]+$//' <<<"$line")
  [[ -z $command || $command == \#* ]] && continue
  case $command in
    "bash deploy/"*) skip "$n" "$command: installs packages as root and builds everything (CI runs deploy/test.sh)" ;;
    "cmake --install"*) skip "$n" "$command: installs into /usr/local (root); the test ri_companion_pkgconfig installs and runs it" ;;
    "cc "*) skip "$n" "$command: needs your prog.c; the test ri_companion_pkgconfig builds one exactly so" ;;
    "python3 -m venv venv && venv/bin/pip install ./client/python")
      skip "$n" "$command: installs from PyPI; the test python_readme_script does exactly so in a venv of its own" ;;
    "python3 client/blender/build_addon.py "*)
      skip "$n" "$command: writes the zip here; the test blender_addon builds it so and installs it into Blender" ;;
    build/bench/*)
      program=${command%% *}
      if [[ -x $build/${program#build/} ]]; then
        skip "$n" "$program: a benchmark (minutes); it is built at ${program#build/} under the build directory"
      else
        fail "$n" "$program: no such program under the build directory"
      fi ;;
    ribrender* | ribtool* | ribfarm* | thesis-scene*) check_synopsis "$n" "$command" ;;
    *) fail "$n" "$command: not known to this test (run it, or give the reason it cannot run here)" ;;
  esac
done <"$readme"
echo "$ran run, $skipped skipped, $failures failed"
((failures == 0))
