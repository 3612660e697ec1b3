#!/usr/bin/env bash
# Replays the hostile-input cases against a release build, each under a 10 s timeout, and
# prints one line per case: verdict, exit status, wall and CPU seconds, and the first line
# of stderr (or of stdout). The verdict is `ok` for exit 0 with non-empty finite output,
# for exit 2 with exactly one stderr line, and for exit 1 with one line naming stdout or
# the file where a write failure is the case; anything else (a timeout, 101, 134, a
# signal, exit 0 with NaN or no output) is `FAIL`. Exit status: the number of failures.
#
#   cargo build --release && tests/hostile_release.sh [path/to/gyrobeam] > outcome.txt
#
# The suite (`cargo test --test lib hostile`) replays the same cases in the test profile;
# this script holds them to the 10 s budget, which a test may not assert.
set -uo pipefail
here="$(cd "$(dirname "$0")/.." && pwd)"
bin="${1:-$here/target/release/gyrobeam}"
limit="${HOSTILE_TIMEOUT:-10}"
work="$(mktemp -d)"
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
failures=0

# The thesis model (eq. 5.70) with FIELD=LITERAL overrides (literals spliced verbatim).
model() {
    local out="$1"
    shift
    python3 - "$out" "$@" <<'EOF'
import sys
fields = {"beam.length_m": "10.0", "beam.mass_per_length_kg_m": "15.0",
          "beam.ei_in_plane_n_m2": "11820.0", "beam.ei_out_of_plane_n_m2": "11820.0",
          "beam.gj_n_m2": "25000.0", "beam.polar_inertia_per_length_kg_m": "2.5",
          "rotor.mass_kg": "5.236", "rotor.spin_inertia_kg_m2": "0.2909",
          "rotor.transverse_inertia_kg_m2": "0.5818"}
for kv in sys.argv[2:]:
    k, v = kv.split("=", 1)
    assert k in fields, k
    fields[k] = v
group = lambda p: ", ".join(f'"{k[len(p):]}": {v}' for k, v in fields.items() if k.startswith(p))
open(sys.argv[1], "w").write('{"beam": {%s}, "rotor": {%s}}\n' % (group("beam."), group("rotor.")))
EOF
}

# A structure example edited by a Python expression on `m` (the parsed JSON).
structure() {
    local out="$1" example="$2" edit="$3"
    "$bin" model --example "$example" >"$out.src" 2>/dev/null
    python3 - "$out" "$edit" <<'EOF'
import json, sys
m = json.load(open(sys.argv[1] + ".src"))
exec(sys.argv[2])
json.dump(m, open(sys.argv[1], "w"))
EOF
}

# case NAME EXPECT ARGS...: EXPECT is `any` (answer or refusal), `refuse`, `answer`, or
# `write` (exit 1 naming the destination; stdout goes to /dev/full). `any=WORD` and
# `refuse=WORD` also require a refusal to contain WORD (the field or flag it must name).
case_() {
    local name="$1" expect="${2%%=*}" word=""
    [ "$2" != "$expect" ] && word="${2#*=}"
    shift 2
    local out="$work/out" err="$work/err" t="$work/time" stdout_to="$work/out"
    [ "$expect" = write ] && stdout_to=/dev/full
    /usr/bin/time -o "$t" -f "%e %U %S" timeout -s KILL "$limit" "$bin" "$@" \
        >"$stdout_to" 2>"$err" </dev/null
    local rc=$?
    [ "$expect" = write ] && : >"$out"
    local wall cpu
    wall="$(tail -1 "$t" | awk '{print $1}')"
    cpu="$(tail -1 "$t" | awk '{printf "%.2f", $2 + $3}')"
    # Drop the structure reader's notice so that a refusal is one line.
    grep -v '^gyrobeam: read a structure model' "$err" | grep -v '^Command ' >"$err.1"
    local lines first verdict=FAIL
    lines="$(wc -l <"$err.1")"
    first="$(head -1 "$err.1")"
    case "$rc" in
    0)
        if [ -s "$out" ] && ! grep -qiwE 'nan|inf|infinity|null' "$out"; then
            [ "$expect" = refuse ] || verdict=ok
        fi
        [ -n "$first" ] || first="$(head -c 100 "$out" | head -1)"
        ;;
    1) [ "$expect" = write ] && [ "$lines" = 1 ] && verdict=ok ;;
    2) [ "$expect" != answer ] && [ "$expect" != write ] && [ "$lines" = 1 ] &&
        case "$first" in *"$word"*) true ;; *) false ;; esac && verdict=ok ;;
    esac
    [ "$verdict" = ok ] || failures=$((failures + 1))
    printf '%-4s %-44s exit %-3s %6ss wall %6ss cpu  %s\n' "$verdict" "$name" "$rc" "$wall" "$cpu" \
        "$(printf '%s' "$first" | cut -c1-200)"
}

# --- aborts and panics on accepted models ---------------------------------------------
model it155.json rotor.transverse_inertia_kg_m2=1e155
case_ transverse_inertia_1e155 any campbell --spin 0:1000:3 --modes 4 --config it155.json
model l1e100.json beam.length_m=1e100
case_ length_1e100 any campbell --spin 0:1000:3 --modes 4 --config l1e100.json
for s in 1e-318 1e-320 1e-323 5e-324; do
    case_ "spin_subnormal_$s" any campbell --spin "$s" --modes 4
done
model m1e300.json beam.mass_per_length_kg_m=1e300
case_ mass_1e300_tiny_spin any campbell --spin 1e-10 --modes 4 --config m1e300.json
case_ modes_spin_f64_max any modes --spin 1.7976931348623157e308 --modes 3
case_ spin_count_u64_max refuse campbell --spin 0:1000:18446744073709551615 --modes 3
case_ spin_count_1e11 refuse campbell --spin 0:1000:100000000000 --modes 3
case_ modes_points_1e6_modes_1000 refuse modes --spin 100 --points 1000000 --modes 1000
case_ fe_simulate_dt_1e-5_t_end_1000 refuse fe simulate --dt 1e-5 --t-end 1000

# --- hangs on extreme fields -------------------------------------------------------------
# A refusal must name the field (the limit is in the same line).
for spec in beam.length_m=1e50 beam.length_m=1e300 beam.gj_n_m2=1e-150 beam.gj_n_m2=1e-300 \
    beam.ei_in_plane_n_m2=1e-300 beam.mass_per_length_kg_m=1e200 \
    beam.mass_per_length_kg_m=1e300 beam.polar_inertia_per_length_kg_m=1e150 \
    beam.polar_inertia_per_length_kg_m=1e300; do
    f="field_${spec//[^a-z0-9]/_}.json"
    field="${spec%%=*}"
    model "$f" "$spec"
    case_ "campbell $spec" "any=$field" campbell --spin 0 --modes 4 --config "$f"
    case_ "modes $spec" "any=$field" modes --spin 0 --modes 3 --config "$f"
    case_ "fe simulate $spec" "any=$field" fe simulate --config "$f"
    case_ "fe truncation $spec" "any=$field" fe truncation --no-response --config "$f"
    case_ "validate $spec" "any=$field" validate --elements 20 --modes 3 --spin 0:100:2 --config "$f"
done
# Formerly refused without the field: validate (FE mass matrix), fe truncation (no bracket).
case_ "validate beam.length_m=1e300 names it" refuse=beam.length_m validate --elements 20 --modes 3 \
    --spin 0:100:2 --config field_beam_length_m_1e300.json
case_ "fe truncation beam.gj_n_m2=1e-150 answers" answer fe truncation --config field_beam_gj_n_m2_1e_150.json
case_ "fe truncation beam.gj_n_m2=1e-300 answers" answer fe truncation --no-response --config field_beam_gj_n_m2_1e_300.json

# --- huge requests -----------------------------------------------------------------------
case_ modes_10000 refuse modes --spin 100 --modes 10000
case_ fe_modes_bodies_2000 refuse fe modes --bodies 2000
case_ fe_modes_elements_4096 refuse fe modes --elements 4096
case_ fe_simulate_t_end_1e6 refuse fe simulate --t-end 1e6
case_ hybrid_fe_elements_2000 refuse hybrid --torque-profile pulse --fe-elements 2000
case_ outofplane_samples_1e6_modes_5000 refuse outofplane --profile step --samples 1000000 --modes 5000
python3 -c "
import sys
w = sys.stdout.write
w('spin_rad_s,mode,frequency_hz\n')
for i in range(1000000):
    w(f'{float(i % 1000)},{1 + i % 3},1.0\n')" >large.csv
case_ validate_against_1e6_rows any validate --against large.csv
rm -f large.csv

# --- NaN or infinity with exit 0 ---------------------------------------------------------
printf 't_s,spin_rad_s\nnan,0\n1,10\n' >nan.csv
printf 't_s,spin_rad_s\n0,inf\n1,10\n' >inf.csv
printf 't_s,spin_rad_s\n0,-1e308\n1e-300,1e308\n1,0\n' >slope.csv
for f in nan.csv inf.csv slope.csv; do
    case_ "outofplane_profile_$f" refuse outofplane --profile "$f" --t-end 1
done
case_ outofplane_duration_1e-320 refuse outofplane --profile ramp --duration 1e-320
case_ outofplane_from_-1e308_to_1e308 refuse outofplane --profile ramp --from=-1e308 --to 1e308
case_ outofplane_accel_1e300_t_end_1e10 refuse outofplane --profile step --accel 1e300 --t-end 1e10
case_ outofplane_t_end_1e300 refuse outofplane --profile step --t-end 1e300
case_ hybrid_torque_1e308 refuse hybrid --torque-profile pulse --torque-n-m 1e308
case_ hybrid_t_end_1e300 refuse hybrid --torque-profile pulse --t-end-s 1e300
case_ fe_simulate_damping_1e300 refuse=--damping fe simulate --damping 1e300
case_ fe_simulate_damping_1e300_midpoint refuse=--damping fe simulate --damping 1e300 --integrator midpoint
case_ "fe simulate --damping 4.59 (just inside)" answer fe simulate --damping 4.59
cat >tiny.json <<'EOF'
{"hub": {"mass_kg": 100.0, "inertia_kg_m2": 50.0, "attachment_radius_m": 1.0},
 "appendage": {"length_m": 1e-80, "mass_per_length_kg_m": 15.0, "ei_n_m2": 11820.0}}
EOF
case_ hybrid_appendage_1e-80 refuse hybrid --torque-profile pulse --config tiny.json
cat >collinear.json <<'EOF'
{"elements":[{"x_m":0,"y_m":0,"mass_kg":1},{"x_m":1,"y_m":0,"mass_kg":1},
 {"x_m":2,"y_m":0,"mass_kg":1},{"x_m":1,"y_m":1,"mass_kg":1}],"attached":[0,1,2],
 "path":[{"displacements_m":[[0,0],[0,0],[0,0],[0,0]]},
         {"displacements_m":[[0,0.1],[0,0],[0,-0.1],[0.1,0]]}]}
EOF
cat >coincident.json <<'EOF'
{"elements":[{"x_m":0,"y_m":0,"mass_kg":1},{"x_m":0,"y_m":0,"mass_kg":1},
 {"x_m":1,"y_m":1,"mass_kg":1}],"attached":[0,1],
 "path":[{"displacements_m":[[0,0],[0,0],[0,0]]},{"displacements_m":[[0,0.1],[0,0],[0.1,0]]}]}
EOF
cat >heavy.json <<'EOF'
{"elements":[{"x_m":0,"y_m":0,"mass_kg":1e300},{"x_m":1,"y_m":0,"mass_kg":1e300},
 {"x_m":1,"y_m":1,"mass_kg":1e300}],
 "path":[{"displacements_m":[[0,0],[0,0],[0,0]]},{"displacements_m":[[0,0.1],[0,0],[0.1,0]]}]}
EOF
for f in collinear.json coincident.json heavy.json; do
    case_ "frames_body_$f" any frames --body "$f"
done

# --- write failures ----------------------------------------------------------------------
case_ full_disk_campbell write campbell --spin 0:1000:3 --modes 3
case_ full_disk_modes write modes --spin 100 --modes 2
case_ full_disk_fe_modes write fe modes
case_ full_disk_frf write frf --spin 100 --input wheel.radial_force --output tip.ux --freq 1:10:5
case_ full_disk_model write model --example tripod
case_ full_disk_figures write figures --only fig5_3 --out "$work/figs"
case_ full_disk_validate write validate --elements 20 --modes 3 --spin 0:100:2
case_ full_disk_fe_simulate write fe simulate
case_ full_disk_outofplane write outofplane --profile step --t-end 1
case_ full_disk_hybrid write hybrid --torque-profile pulse
case_ full_disk_jitter write jitter --spin 0:1000:11 --static-imbalance 1e-4 --output tip.ux
case_ full_disk_statespace write statespace --spin 100 --inputs wheel.radial_force --outputs tip.ux
case_ full_disk_critical_speeds write critical-speeds --spin 0:1000:11
case_ full_disk_complex_modes write complex-modes --spin 100
"$bin" campbell --spin 5 --modes 0 2>/dev/full
rc=$?
if [ "$rc" = 2 ]; then v=ok; else v=FAIL; failures=$((failures + 1)); fi
printf '%-4s %-44s exit %-3s\n' "$v" unwritable_stderr "$rc"
"$bin" campbell --spin 0:1000:20000 --modes 5 2>"$work/err" | head -c 0
rc="${PIPESTATUS[0]}"
if [ "$rc" != 0 ] && [ "$rc" != 101 ] && [ "$rc" != 134 ] && ! grep -q panicked "$work/err"; then
    v=ok
else
    v=FAIL
    failures=$((failures + 1))
fi
printf '%-4s %-44s exit %-3s\n' "$v" closed_pipe_campbell "$rc"
"$bin" figures --only fig5_3 --out "$work/pfigs" 2>"$work/err" | head -c 0
rc="${PIPESTATUS[0]}"
if [ "$rc" != 101 ] && [ "$rc" != 134 ] && ! grep -q panicked "$work/err"; then
    v=ok
else
    v=FAIL
    failures=$((failures + 1))
fi
printf '%-4s %-44s exit %-3s\n' "$v" closed_pipe_figures "$rc"

# --- valid input accepted (or named) -----------------------------------------------------
case_ fe_campbell_spin_-5 answer fe campbell --spin -5 --modes 3
case_ validate_spin_-1000 answer validate --elements 20 --modes 3 --spin -1000
case_ campbell_modes_-3 refuse campbell --spin 5 --modes -3
model zero.json rotor.mass_kg=0 rotor.spin_inertia_kg_m2=0 rotor.transverse_inertia_kg_m2=0
case_ zero_rotor_modes answer modes --spin 100 --modes 3 --config zero.json
case_ zero_rotor_fe_modes answer fe modes --config zero.json
case_ zero_rotor_fe_simulate answer fe simulate --config zero.json
case_ zero_rotor_fe_truncation answer fe truncation --no-response --config zero.json
case_ zero_rotor_figures any figures --only fig5_3 --out "$work/zfig" --config zero.json
case_ modes_spin_1e20 answer modes --spin 1e20 --modes 3
case_ campbell_spin_-1e308_1e308_3 answer campbell --spin=-1e308:1e308:3 --modes 3
for lit in 1e309 NaN Infinity; do
    model "lit_$lit.json" "beam.gj_n_m2=$lit"
    case_ "model_literal_$lit" refuse campbell --spin 0 --modes 2 --config "lit_$lit.json"
done
printf 'spin_rad_s,mode,frequency_hz\n0,2,0.5\n0,x,0.5\n' >badline.csv
case_ validate_csv_line_number refuse validate --against badline.csv
printf '# FE results\nspin_rad_s,mode,frequency_hz\n0,2,0.5\n' >comment.csv
case_ validate_comment_before_header any validate --against comment.csv
printf 'spin_rad_s,mode,frequency_hz\n' >header.csv
case_ validate_header_only refuse validate --against header.csv
case_ fe_truncation_modes_1000 refuse fe truncation --no-response --modes 1000
case_ figures_out_empty refuse figures --only fig5_3 --out ""

# --- structure models: extreme speeds and huge requests ------------------------------------
"$bin" model --example tripod >tripod.json 2>/dev/null
for method in exact fe; do
    for s in 1e6 1e9 1e12 1.7976931348623157e308 -1e6; do
        case_ "tripod campbell $method $s" any campbell --config tripod.json --method "$method" --spin="$s" --modes 4
        case_ "tripod modes $method $s" any modes --config tripod.json --method "$method" --spin="$s" --modes 4
    done
done
structure tripod_fast.json tripod 'm["rotors"][0]["spin_rad_s"] = 1e300'
case_ tripod_file_spin_1e300 refuse campbell --config tripod_fast.json --spin 0 --modes 4
structure tripod_fine.json tripod 'm["beams"][0]["elements"] = 10**15'
for cmd in "campbell --spin 0 --modes 4" "modes --spin 0 --modes 4" "simulate --duration 0.01" \
    "critical-speeds --spin 0:1000:11" "complex-modes --spin 100" "matrices --out $work/mx"; do
    # shellcheck disable=SC2086
    case_ "tripod 1e15 elements: ${cmd%% *}" refuse $cmd --config tripod_fine.json
done
structure tripod_dense.json tripod 'm["beams"][0]["elements"] = 5000'
case_ "tripod 5000 elements (30,000 dof, just inside)" answer campbell --config tripod_dense.json --method fe --spin 0:1000:101 --modes 20
structure tripod_denser.json tripod 'm["beams"][0]["elements"] = 6000'
case_ "tripod 6000 elements (36,000 dof)" refuse campbell --config tripod_denser.json --spin 0 --modes 4
structure l6k.json l-frame 'for b in m["beams"]: b["elements"] = 500'
case_ "l-frame 6,007 dof, 100 modes" refuse campbell --config l6k.json --method fe --spin 0 --modes 100
case_ "l-frame 6,007 dof, 60 modes (just inside)" answer campbell --config l6k.json --method fe --spin 0 --modes 60
case_ "l-frame 6,007 dof, complex-modes 280 modes" any complex-modes --config l6k.json --spin 100 --modes 280
case_ tripod_modes_spin_0 answer modes --config tripod.json --spin 0 --modes 4
case_ tripod_campbell_exact_max_sweep refuse campbell --config tripod.json --method exact --spin 0:1000:1000000 --modes 10
case_ tripod_campbell_fe_max_sweep refuse campbell --config tripod.json --method fe --spin 0:1000:1000000 --modes 10
case_ tripod_campbell_fe_modes_100000 refuse campbell --config tripod.json --method fe --spin 0 --modes 100000
case_ tripod_modes_2000 any modes --config tripod.json --spin 0 --modes 2000
case_ tripod_keep_100000 any campbell --config tripod.json --keep 100000 --spin 0 --modes 4

# --- response commands -------------------------------------------------------------------
case_ frf_freq_count_u64_max refuse frf --spin 100 --input wheel.radial_force --output tip.ux --freq 0.01:100:18446744073709551615
case_ frf_freq_count_1e8 refuse frf --spin 100 --input wheel.radial_force --output tip.ux --freq 0.01:100:100000000
case_ frf_elements_100000 refuse frf --spin 100 --elements 100000 --input wheel.radial_force --output tip.ux --freq 1
case_ statespace_elements_100000 refuse statespace --spin 100 --elements 100000 --inputs wheel.radial_force --outputs tip.ux
case_ statespace_modes_100000 any statespace --spin 100 --modes 100000 --inputs wheel.radial_force --outputs tip.ux
case_ statespace_tripod_modes_100000 any statespace --spin 100 --config tripod.json --modes 100000 --inputs wheel_a.radial_force --outputs apex.ux
case_ jitter_speeds_1e6 refuse jitter --spin 0:1000:1000000 --static-imbalance 1e-4 --output tip.ux
case_ jitter_tripod_speeds_1e6 refuse jitter --config tripod.json --spin 0:1000:1000000 --static-imbalance 1e-4 --output apex.ux
case_ critical_speeds_grid_1e6 refuse critical-speeds --spin 0:1000:1000000
case_ critical_speeds_branches_100000 refuse critical-speeds --spin 0:1000:1000 --branches 100000
case_ critical_speeds_tripod_grid_1e5 refuse critical-speeds --config tripod.json --spin 0:1000:100000
case_ complex_modes_elements_100000 refuse complex-modes --spin 100 --elements 100000
case_ complex_modes_tripod_modes_100000 any complex-modes --spin 100 --config tripod.json --modes 100000
case_ frf_tripod_spin_1e300 refuse frf --config tripod.json --spin 1e300 --input wheel_a.radial_force --output apex.ux --freq 1
# The beam's modal model: the spin limit of its rotor momentum (the closed form takes any).
case_ frf_beam_spin_1e300 refuse=--spin frf --spin 1e300 --input wheel.radial_force --output tip.ux --freq 1
case_ frf_beam_spin_1e20 refuse=--spin frf --spin 1e20 --input tip.fx --output tip.ux --freq 1
case_ "frf beam spin 8e6 (just inside)" answer frf --spin 8e6 --input wheel.radial_torque --output tip.ry --freq 1
case_ jitter_beam_spin_1e300 refuse=--spin jitter --spin 0:1e300:3 --static-imbalance 1e-4 --output tip.ux
case_ statespace_beam_spin_1e300 refuse=--spin statespace --spin 1e300 --inputs wheel.radial_force --outputs tip.ux
case_ complex_modes_beam_spin_1e300 refuse=--spin complex-modes --spin 1e300
case_ critical_speeds_beam_fe_spin_1e300 refuse=--spin critical-speeds --fe --spin 0:1e300:5
case_ critical_speeds_beam_closed_form_spin_1e300 answer critical-speeds --spin 0:1e300:5

# --- profiles, imported matrices with beams, axes, far positions, servos (round 2) ---------
"$bin" model --example l-frame >l.json 2>/dev/null
printf '0,1e6x\n1,0\n' >typo.csv
case_ profile_csv_unparsed_first_line refuse=typo.csv simulate --config l.json --profile wheel_tip=csv:typo.csv --duration 0.01
printf 't_s,spin_rad_s\n0,0\n0.005,1e16\n' >fast.csv
case_ profile_csv_above_speed_limit refuse=fast.csv simulate --config l.json --profile wheel_tip=csv:fast.csv --duration 0.01
case_ profile_step_above_speed_limit refuse=--profile simulate --config l.json --profile wheel_tip=step:0:1e16:0.001 --duration 0.01
"$bin" matrices --config l.json --out lsplit --structure-only >/dev/null 2>&1
python3 - <<'EOF2'
import json
m = json.load(open("lsplit/model.json"))
m["nodes"] = [{"name": "ext", "position_m": [5.0, 6.0, 0.0]}]
m["beams"] = [{"name": "boom", "from": "tip", "to": "ext", "mass_per_length_kg_m": 2.0,
               "ea_n": 5.0e7, "section_y": [-1.0, 0.0, 0.0], "ei_y_n_m2": 1.5e4,
               "ei_z_n_m2": 1.0e4, "gj_n_m2": 8.0e3, "polar_inertia_per_length_kg_m": 0.01,
               "elements": 4}]
m["lines_of_sight"] = [{"name": "los", "terms": [{"node": "tip", "dof": "rz", "weight": 1.0}]}]
json.dump(m, open("lsplit/ext.json", "w"))
EOF2
case_ imported_plus_beam answer campbell --config lsplit/ext.json --spin 0:600:3 --modes 6
case_ imported_line_of_sight answer frf --config lsplit/ext.json --input wheel_tip.radial_torque --output los --freq 1
structure axes.json l-frame 'm["rotors"][1]["axis"] = [1e200, 0, 0]; m["beams"][0]["section_y"] = [0, 1e-200, 0]'
case_ axes_1e200_1e-200 answer campbell --config axes.json --spin 300 --modes 3
structure far.json l-frame 'for n in m["nodes"]: n["position_m"] = [x + 1e15 for x in n["position_m"]]'
case_ positions_offset_1e15 refuse=position_m campbell --config far.json --spin 300 --modes 3
structure servo.json l-frame 'm["cmgs"][0]["gimbal_stiffness_n_m_rad"] = 1.7976931348623157e308'
case_ servo_stiffness_f64_max refuse=gimbal_stiffness campbell --config servo.json --method fe --spin 0 --modes 4

echo "# $failures failure(s)"
exit "$failures"
