# Sourced by scripts/bench_compare.sh and scripts/speed/parts.sh: a commit checked out in a
# temporary folder and built there, the folder removed again when the script exits.

# ref_worktree REF: sets $work to a new temporary folder and checks REF out at $work/ref.
ref_worktree() {
    work=$(mktemp -d)
    trap ref_worktree_remove EXIT INT TERM
    git worktree add -q --detach "$work/ref" "$1"
}

ref_worktree_remove() {
    git worktree remove --force "$work/ref" >/dev/null 2>&1 || true
    rm -rf "$work"
}

# release_build SOURCE BUILD: a release build of SOURCE in BUILD, without the tests.
release_build() {
    # -Dtests was a boolean before it became a feature option (auto): SOURCE may have either.
    local tests=false
    if grep -q "type : 'feature'" "$1/meson_options.txt"; then
        tests=disabled
    fi
    meson setup "$2" "$1" --buildtype=release -Dtests=$tests >/dev/null
    ninja -C "$2" >/dev/null
}
