#!/usr/bin/env bash
# Fetches Maestro 2 (INTO-CPS co-simulation orchestration engine, Java) once from Maven Central
# into a cache outside the repository, through Maven only, and prints the jar's path. A cached
# jar returns at once. Needs java (17) and mvn (Debian packages default-jre-headless, maven).
#   AFTC_CACHE   cache root (default ~/.cache/aftc-cosim)
set -euo pipefail

MAESTRO_VERSION=2.3.0
CACHE="${AFTC_CACHE:-$HOME/.cache/aftc-cosim}/maestro-$MAESTRO_VERSION"
JAR="$CACHE/maestro-$MAESTRO_VERSION-jar-with-dependencies.jar"

fail() { echo "error: tools/fetch_maestro.sh: $*" >&2; exit 2; }

if [ ! -s "$JAR" ]; then
    command -v mvn >/dev/null || fail "mvn not found (apt-get install maven)"
    mkdir -p "$CACHE"
    mvn -q -B org.apache.maven.plugins:maven-dependency-plugin:3.6.1:copy \
        -Dartifact="org.into-cps.maestro:maestro:$MAESTRO_VERSION:jar:jar-with-dependencies" \
        -DoutputDirectory="$CACHE" >&2 || fail "mvn could not fetch Maestro $MAESTRO_VERSION"
    [ -s "$JAR" ] || fail "mvn wrote no $JAR"
fi
echo "$JAR"
