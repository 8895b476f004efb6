#!/usr/bin/env bash
# Builds the Debian package, unpacks it into a scratch root and runs the installed programs from
# there, so the installed layout is proven to work outside the build tree. Also validates the
# desktop entry and AppStream file, runs lintian (no errors allowed) and checks that the man pages
# name every option the programs' --help lists.
set -euo pipefail
build_dir=$1
source_dir=$2
scratch=$(mktemp -d)
trap 'rm -rf "$scratch"' EXIT

cd "$build_dir"
cpack -G DEB -D CPACK_OUTPUT_FILE_PREFIX="$scratch/pkg" > "$scratch/cpack.log" 2>&1 || { cat "$scratch/cpack.log"; exit 1; }
deb=$(ls "$scratch"/pkg/fingerjoint_*.deb)
echo "package: $(basename "$deb")"

if command -v lintian > /dev/null; then
  lintian --suppress-tags initial-upload-closes-no-bugs "$deb" 2>&1 | { grep -v 'root privileges' || true; } | tee "$scratch/lintian.log"
  if grep -q '^E:' "$scratch/lintian.log"; then echo "lintian reports errors"; exit 1; fi
else
  echo "lintian not installed: skipped"
fi

root="$scratch/root"
dpkg -x "$deb" "$root"
cli="$root/usr/bin/fingerjoint-cli"
gui="$root/usr/bin/fingerjoint"
test -x "$cli" && test -x "$gui"

version=$("$cli" --version)
echo "$version"
[[ "$version" == "fingerjoint-cli "* ]]
gui_version=$(QT_QPA_PLATFORM=offscreen "$gui" --version)
echo "$gui_version"
[[ "$gui_version" == *"${version#fingerjoint-cli }"* ]]

samples="$root/usr/share/fingerjoint/samples"
"$cli" detect --background "$samples/background.png" --json "$scratch/out.json" --overlay "$scratch/ov" "$samples/hand.png"
grep -q '"status": "detected"' "$scratch/out.json" || { echo "the installed sample was not detected"; cat "$scratch/out.json"; exit 1; }
test -s "$scratch/ov/hand_overlay.png"

desktop-file-validate "$root/usr/share/applications/org.fingerjoint.FingerJoint.desktop"
appstreamcli validate --no-net --pedantic "$root/usr/share/metainfo/org.fingerjoint.FingerJoint.metainfo.xml" > /dev/null
test -s "$root/usr/share/man/man1/fingerjoint.1.gz" && test -s "$root/usr/share/man/man1/fingerjoint-cli.1.gz"

# The translations are embedded: on a Danish locale the installed program speaks Danish.
da_help=$(env -u LC_ALL -u LANGUAGE LANG=da_DK.UTF-8 XDG_CONFIG_HOME="$scratch/config" \
  QT_QPA_PLATFORM=offscreen "$gui" --help)
grep -q "Detektion af fingerled" <<< "$da_help" || { echo "the installed GUI is not Danish on a Danish locale"; echo "$da_help"; exit 1; }

# Every option of every --help must appear in the man page.
check_options() {  # $1 man page, then the help text on stdin
  local page=$1 missing=0 text
  # Read the page once: with pipefail, `zcat | grep -q` fails at random once the page is longer
  # than a pipe buffer (grep quits at the first match and zcat dies of SIGPIPE).
  text=$(zcat "$page" | sed 's/\\-/-/g')
  for opt in $(grep -oE -- '--[a-z][a-z0-9-]+' | sort -u); do
    if ! grep -q -- "$opt" <<< "$text"; then echo "$(basename "$page") lacks $opt"; missing=1; fi
  done
  return $missing
}
QT_QPA_PLATFORM=offscreen "$gui" --help | check_options "$root/usr/share/man/man1/fingerjoint.1.gz"
for cmd in "" $("$cli" --help | awk '/^SUBCOMMANDS:/{f=1;next} f && NF {print $1}'); do
  "$cli" $cmd --help | check_options "$root/usr/share/man/man1/fingerjoint-cli.1.gz"
done
echo "package test passed"
