#!/usr/bin/env bash
# CLI tests of the input readers through `lgp gen --domain` and `lgp check`: a broken domain,
# a deep PDDL nesting, a binary file, a directory or FIFO where a file belongs. Each exits 2 with
# the file and position in the message and writes nothing.
# Usage: readers_test.sh LGP SOURCE_DIR WORK_DIR CASE (harness: cli_lib.sh)
source "$(dirname "$0")/cli_lib.sh" "$@"
domain=$src/assets/domains/tower.pddl

# deep_domain FILE: the tower domain with 30,000 nested (and ...) in a precondition.
deep_domain() {
  python3 - "$domain" "$1" <<'PY'
import sys
d = open(sys.argv[1]).read()
i = d.index("(and", d.index(":precondition"))
j, depth = i, 0
while True:  # j: the ')' that closes the precondition
    depth += {"(": 1, ")": -1}.get(d[j], 0)
    if depth == 0:
        break
    j += 1
n = 30000
open(sys.argv[2], "w").write(d[:i] + "(and " * n + d[i:j + 1] + ")" * n + d[j + 1:])
PY
}

case $case in
  gen_checks_the_domain)
    fixtures=(unknown.pddl binary.pddl deep.pddl parens.pddl no-movable.pddl domains)
    out=$work/scene.yaml
    sed 's/(free ?p1)/(fre ?p1)/' "$domain" >"$work/unknown.pddl"
    expect 2 gen --objects 5 --domain "$work/unknown.pddl" -o "$out"
    contains "$work/err" "unknown.pddl:61:65: 'action place-board-on-2: precondition': unknown predicate 'fre'"
    nothing_written "lgp gen --domain with an unknown predicate"

    printf '(define\000\001garbage' >"$work/binary.pddl"
    expect 2 gen --objects 5 --domain "$work/binary.pddl" -o "$out"
    contains "$work/err" "binary.pddl: is not a text file (byte 0x00 at offset 7)"
    grep -q garbage "$work/err" && fail "the binary domain's bytes were echoed: $(cat "$work/err")"
    nothing_written "lgp gen --domain with a binary file"

    deep_domain "$work/deep.pddl"
    expect 2 gen --objects 5 --domain "$work/deep.pddl" -o "$out"
    contains "$work/err" "nested more than 64 lists deep (the nesting limit of the PDDL reader)"
    nothing_written "lgp gen --domain with a deep nesting"

    python3 -c "import sys; open(sys.argv[1],'w').write('('*1000000 + ')'*1000000)" "$work/parens.pddl"
    expect 2 gen --objects 5 --domain "$work/parens.pddl" -o "$out"
    contains "$work/err" "parens.pddl:1:65: this '(' is nested more than 64 lists deep"
    nothing_written "lgp gen --domain with 10^6 parentheses"

    # A domain that parses but lacks what the tower problem needs: named with its position.
    sed 's/(movable ?o - object)//; s/(movable ?[a-z0-9]*)//g' "$domain" >"$work/no-movable.pddl"
    expect 2 gen --objects 5 --domain "$work/no-movable.pddl" -o "$out"
    contains "$work/err" "no-movable.pddl:22:3: 'predicates': the tower domain needs a predicate 'movable'"
    nothing_written "lgp gen --domain without 'movable'"

    mkdir -p "$work/domains"
    expect 2 gen --objects 5 --domain "$work/domains" -o "$out"
    contains "$work/err" "is a directory"
    nothing_written "lgp gen --domain DIRECTORY"
    ;;

  check_deep_and_special_files)
    mkdir -p "$work/scenes" "$work/domains"
    cp "$src/assets/scenes/tower3.yaml" "$work/scenes/"
    deep_domain "$work/domains/tower.pddl"
    expect 2 check "$work/scenes/tower3.yaml"
    contains "$work/err" "tower.pddl:"
    contains "$work/err" "nested more than 64 lists deep"
    # A directory and a FIFO where the domain belongs: named as such; the FIFO is not opened
    # (that would block: the timeout turns a hang into a failure).
    rm "$work/domains/tower.pddl"
    mkdir "$work/domains/tower.pddl"
    expect 2 check "$work/scenes/tower3.yaml"
    contains "$work/err" "tower3.yaml:5:9: 'domain': the domain file '$work/domains/tower.pddl' is a directory"
    rmdir "$work/domains/tower.pddl"
    mkfifo "$work/domains/tower.pddl"
    printf '#!/bin/sh\nexec timeout 10 "%s" "$@"\n' "$lgp" >"$work/lgp-timeout"
    chmod +x "$work/lgp-timeout"
    program=$work/lgp-timeout
    expect 2 check "$work/scenes/tower3.yaml"
    contains "$work/err" "is a FIFO (named pipe), not a regular file"
    expect 2 check "$work/domains/tower.pddl"
    contains "$work/err" "the scene file is a FIFO (named pipe), not a regular file"
    program=$lgp
    expect 2 check "$work/scenes"
    contains "$work/err" "scenes: the scene file is a directory"
    # 200,000 nested lists of YAML: the limit named, not "bad file".
    python3 -c "import sys; open(sys.argv[1],'w').write('['*200000 + ']'*200000)" "$work/deep.yaml"
    expect 2 check "$work/deep.yaml"
    contains "$work/err" "deep.yaml:1:"
    contains "$work/err" "the YAML is nested more than 32 maps or lists deep here"
    # An open quote in name: the quote, not a missing 'domain' at 1:1.
    sed 's/^name: tower3/name: "tower3/' "$src/assets/scenes/tower3.yaml" >"$work/scenes/quote.yaml"
    expect 2 check "$work/scenes/quote.yaml"
    contains "$work/err" "quote.yaml:4:7: this quoted string is never closed"
    ;;

  *) fail "unknown case" ;;
esac
echo "ok [$case]"
