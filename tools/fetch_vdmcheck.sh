#!/usr/bin/env bash
# Fetches VDMCheck2 1.1.3, the INTO-CPS formal checker of FMI 2.0 model descriptions, from Maven
# Central into a cache outside the repository, laid out as it runs: vdmcheck2.jar with
# xsd2vdm.jar, vdmj.jar, annotations.jar and fmuReader.jar next to it under those names, and the
# folders fmi2schema/ (from vdmcheck2.jar), fmi2-static-model/ and fmi2-rule-model/ (the VDM-SL
# models, from the static-model and rule-model artifacts). Prints the folder; a cached one
# returns at once. Needs java and mvn (Debian packages default-jre-headless, maven).
#   AFTC_CACHE   cache root (default ~/.cache/aftc-cosim)
set -euo pipefail

VERSION=1.1.3
VDMJ_VERSION=4.5.0   # the one org.into-cps.vdmcheck:vdmcheck:1.1.3 (the parent pom) names
CACHE="${AFTC_CACHE:-$HOME/.cache/aftc-cosim}/vdmcheck2-$VERSION"
ARTIFACTS=(
    "org.into-cps.vdmcheck.fmi2:vdmcheck2:$VERSION"
    "org.into-cps.vdmcheck.fmi2:static-model:$VERSION"
    "org.into-cps.vdmcheck.fmi2:rule-model:$VERSION"
    "org.into-cps.vdmcheck:xsd2vdm:$VERSION"
    "org.into-cps.vdmcheck:fmuReader:$VERSION"
    "dk.au.ece.vdmj:vdmj:$VDMJ_VERSION"
    "dk.au.ece.vdmj:annotations:$VDMJ_VERSION"
)

fail() { echo "error: tools/fetch_vdmcheck.sh: $*" >&2; exit 2; }

if [ -f "$CACHE/complete" ]; then
    echo "$CACHE"
    exit 0
fi
command -v java >/dev/null || fail "java not found (Debian package default-jre-headless)"
command -v mvn >/dev/null || fail "mvn not found (Debian package maven)"
command -v jar >/dev/null || command -v unzip >/dev/null || fail "neither jar nor unzip found"

mkdir -p "$(dirname "$CACHE")"
work="$(mktemp -d "$CACHE.partial.XXXXXX")"
trap 'rm -rf "$work"' EXIT
for artifact in "${ARTIFACTS[@]}"; do
    mvn -q -B dependency:copy -Dartifact="$artifact" -DoutputDirectory="$work" \
        -Dmdep.stripVersion=true >"$work/mvn.log" 2>&1 \
        || fail "mvn could not fetch $artifact from Maven Central (log: $(tail -n 3 "$work/mvn.log" | tr '\n' ' '))"
done
extract() {  # extract JAR FOLDER: the folder FOLDER/ of JAR into the cache
    if command -v unzip >/dev/null; then
        unzip -q -o "$work/$1" "$2/*" -d "$work"
    else
        (cd "$work" && jar xf "$1" "$2")
    fi
}
extract vdmcheck2.jar fmi2schema
extract static-model.jar fmi2-static-model
extract rule-model.jar fmi2-rule-model
rm -f "$work/mvn.log" "$work/static-model.jar" "$work/rule-model.jar"
touch "$work/complete"
rm -rf "$CACHE"
mv "$work" "$CACHE"
trap - EXIT
echo "$CACHE"
