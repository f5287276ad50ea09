#!/usr/bin/env bash
# Robustness probes of the glint CLI: bad input never crashes it, never hangs it (ctest TIMEOUT),
# never loses a file. Each failing probe must exit with status 1, print exactly one line to
# stderr ("glint: <file>[:line[:column]]: why") naming the offending file, create no output file
# and leave no temporary file behind; an existing output file must survive a failed render.
# Usage: cli_probes.sh GLINT DATA_DIR PROBE   (registered per probe by tests/robustness/CMakeLists.txt)
set -u
glint=$1
data=$2
probe=$3

work=$(mktemp -d "${TMPDIR:-/tmp}/glint-probe.XXXXXX")
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 2

failures=0
fail() {
  echo "FAIL [$probe]: $*" >&2
  failures=$((failures + 1))
}

# expect_failure NEEDLE OUTPUT ARGS...: runs glint ARGS, which must fail cleanly mentioning NEEDLE
# and must not create OUTPUT (nor any other new file in the work directory).
expect_failure() {
  local needle=$1 output=$2
  shift 2
  local before after status lines failed=$failures
  before=$(ls -A)
  "$glint" "$@" >stdout.txt 2>stderr.txt
  status=$?
  after=$(ls -A)
  [ "$status" -eq 1 ] || fail "exit status $status, expected 1 (glint $*)"
  lines=$(wc -l <stderr.txt)
  [ "$lines" -eq 1 ] || fail "stderr has $lines lines, expected exactly one: $(cat stderr.txt)"
  grep -q "^glint: " stderr.txt || fail "message does not start with 'glint: ': $(cat stderr.txt)"
  grep -qF -- "$needle" stderr.txt || fail "message does not mention '$needle': $(cat stderr.txt)"
  [ -e "$output" ] && [ "$output" != "keep.png" ] && fail "output $output exists after a failed render"
  # Only glint's stdout/stderr captures may be new; anything else is a leftover temporary.
  local extra
  extra=$(comm -13 <(echo "$before" | grep -v -e '^stdout.txt$' -e '^stderr.txt$' | sort) \
                   <(echo "$after" | grep -v -e '^stdout.txt$' -e '^stderr.txt$' | sort))
  [ -z "$extra" ] || fail "files left behind: $extra"
  [ "$failures" -eq "$failed" ] && echo "ok [$probe]: $(cat stderr.txt)"
  return 0
}

# A scene with one textured cube whose texture is the given path (relative to the scene).
textured_scene() {
  cat >"$1" <<JSON
{
  "output": { "width": 32, "height": 32 },
  "materials": { "m": { "texture": { "path": "$2" } } },
  "objects": [ { "shape": { "type": "cube" }, "material": "m" } ]
}
JSON
}

case "$probe" in
  missing_file) expect_failure "no/such/scene.json" out.png render no/such/scene.json -o out.png ;;
  missing_obj) expect_failure "missing.obj" out.png render missing.obj -o out.png ;;
  directory) mkdir scene.d && expect_failure "scene.d" out.png render scene.d -o out.png ;;
  directory_obj) mkdir model.obj && expect_failure "model.obj" out.png render model.obj -o out.png ;;
  fifo) mkfifo pipe.json && expect_failure "pipe.json" out.png render pipe.json -o out.png ;;
  device) expect_failure "/dev/zero" out.png render /dev/zero -o out.png ;;
  empty_scene) : >empty.json && expect_failure "empty.json:1" out.png render empty.json -o out.png ;;
  syntax_error)
    printf '{\n  "output": { "width": 32 },\n  "objects": [ , ]\n}\n' >bad.json
    expect_failure "bad.json:3:" out.png render bad.json -o out.png ;;
  truncated_scene)
    # A scene file cut off mid-object: the message names the file and the line where it ends.
    printf '{\n  "output": { "width": 32,\n    "height": 32\n' >cut.json
    expect_failure "cut.json:" out.png render cut.json -o out.png ;;
  obj_truncated_face)
    printf 'v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2' >cut.obj
    expect_failure "cut.obj" out.png render cut.obj -o out.png ;;
  binary_scene)
    cp "$data/random_bytes.png" garbage.json
    expect_failure "garbage.json" out.png render garbage.json -o out.png ;;
  obj_wrong_index)
    cp "$data/wrong_index.obj" .
    expect_failure "wrong_index.obj:5" out.png render wrong_index.obj -o out.png ;;
  obj_huge_index)
    cp "$data/huge_index.obj" .
    expect_failure "huge_index.obj:5" out.png render huge_index.obj -o out.png ;;
  obj_binary)
    cp "$data/random_bytes.png" garbage.obj
    expect_failure "garbage.obj" out.png render garbage.obj -o out.png ;;
  mesh_missing)
    printf '{\n  "objects": [\n    { "mesh": "gone.obj" }\n  ]\n}\n' >scene.json
    expect_failure "scene.json:3" out.png render scene.json -o out.png ;;
  texture_truncated)
    cp "$data/truncated.png" tex.png && textured_scene scene.json tex.png
    expect_failure "tex.png" out.png render scene.json -o out.png ;;
  texture_random_bytes)
    cp "$data/random_bytes.png" tex.png && textured_scene scene.json tex.png
    expect_failure "tex.png" out.png render scene.json -o out.png ;;
  texture_huge_declared)
    cp "$data/huge_declared.png" tex.png && textured_scene scene.json tex.png
    expect_failure "tex.png" out.png render scene.json -o out.png ;;
  texture_directory)
    mkdir tex.png && textured_scene scene.json tex.png
    expect_failure "tex.png" out.png render scene.json -o out.png ;;
  texture_missing)
    textured_scene scene.json nothere.png
    expect_failure "nothere.png" out.png render scene.json -o out.png ;;
  size_huge) expect_failure "--size" out.png render --size 100000x100000 -o out.png ;;
  size_zero) expect_failure "--size" out.png render --size 0x10 -o out.png ;;
  size_negative) expect_failure "--size" out.png render --size -5x10 -o out.png ;;
  size_garbage) expect_failure "--size" out.png render --size 12 -o out.png ;;
  size_overflow) expect_failure "--size" out.png render --size 99999999999999999999x2 -o out.png ;;
  scene_huge_output)
    printf '{ "output": { "width": 100000, "height": 100000 } }\n' >huge.json
    expect_failure "huge.json:1" out.png render huge.json -o out.png ;;
  output_missing_dir) expect_failure "no/such/dir/out.png" no/such/dir/out.png render --size 8x8 -o no/such/dir/out.png ;;
  output_under_file) : >plain && expect_failure "plain/out.png" plain/out.png render --size 8x8 -o plain/out.png ;;
  output_is_directory)
    mkdir out.png && touch out.png/inside
    expect_failure "out.png" missing.png render --size 8x8 -o out.png
    [ -f out.png/inside ] || fail "the directory named as output lost its contents" ;;
  output_kept_on_failure)
    # A failed render must not touch an existing output file.
    printf 'precious' >keep.png
    cp "$data/wrong_index.obj" .
    expect_failure "wrong_index.obj" keep.png render wrong_index.obj -o keep.png
    [ "$(cat keep.png)" = "precious" ] || fail "the existing output file was changed by a failed render" ;;
  bench_missing) expect_failure "nope.json" out.png bench nope.json --frames 1 ;;
  nan_model)
    # NaN/inf/huge vertices: rendering may succeed or fail cleanly, never crash.
    cp "$data/nan_vertices.obj" .
    "$glint" render nan_vertices.obj --size 32x32 -o out.png >stdout.txt 2>stderr.txt
    status=$?
    case "$status" in
      0) [ -s out.png ] || fail "exit 0 without an output image" ;;
      1) [ -e out.png ] && fail "output exists after failure"; [ "$(wc -l <stderr.txt)" -eq 1 ] || fail "not one message" ;;
      *) fail "exit status $status: $(cat stderr.txt)" ;;
    esac
    echo "ok [$probe]: status $status" ;;
  success_replaces)
    # The control: a good render atomically replaces the output and leaves nothing else.
    printf 'old' >out.png
    "$glint" render --size 16x8 -o out.png >stdout.txt 2>stderr.txt || fail "render failed: $(cat stderr.txt)"
    [ "$(head -c 4 out.png | od -An -tx1 | tr -d ' ')" = "89504e47" ] || fail "out.png is not a PNG"
    [ "$(ls -A | sort | tr '\n' ' ')" = "out.png stderr.txt stdout.txt " ] || fail "unexpected files: $(ls -A)" ;;
  *) echo "unknown probe $probe" >&2; exit 2 ;;
esac
[ "$failures" -eq 0 ]
