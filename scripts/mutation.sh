#!/usr/bin/env bash
# Mutation testing: make one small change to lib/ at a time (flip a comparison, drop a clamp,
# swap two outputs...), rebuild build-mutation/ and run the unit tests. A change no test
# notices (a survivor) is a missing test, or an equivalent mutant that changes nothing one
# could observe. Each file is restored after its mutant, and on any exit (Ctrl-C included).
#
#   scripts/mutation.sh             every mutant, then a table and the counts
#   scripts/mutation.sh N7 S3       only these
#   scripts/mutation.sh --dry-run   check every mutant still applies (no build)
#
# Heavy (a build and the tests per mutant): run it alone, under nice -n 19. The fast C unit
# tests (every one of tests/meson.build's unit_tests but pole, which takes half a minute) run
# first; test_pole and test_cli only for a mutant they all miss. golden is left out on purpose:
# it pins whole runs, so it would kill nearly every mutant and hide what the behaviour tests
# miss. MUTATION_TESTS and MUTATION_SLOW_TESTS override the lists.
set -u
cd "$(dirname "$0")/.."
build=build-mutation
fast_tests=${MUTATION_TESTS:-"rng genome network neat spec experiment sim sim_api motion push morph
    gathering resume energy team foreign eval_threads roles original export kernels neat_code elites
    body light"}
slow_tests=${MUTATION_SLOW_TESTS:-"pole cli"}

ids=() files=() exprs=() whats=()
declare -A why_equivalent
# mutant ID FILE SED-EXPRESSION WHAT-IT-BREAKS
mutant() {
    ids+=("$1")
    files+=("lib/$2")
    exprs+=("$3")
    whats+=("$4")
}
# equivalent ID REASON: a mutant no test can kill, because nothing observable changes.
equivalent() {
    why_equivalent[$1]=$2
}

mutant N1 neat.c 's/if (stagnant \&\& s != best_species)/if (stagnant \&\& s != best_species \&\& 0)/' \
    "stagnation removed"
mutant N2 neat.c 's/if (stagnant \&\& s != best_species)/if (stagnant \&\& (s != best_species || 1))/' \
    "stagnation also starves the best species"
mutant N3 neat.c 's/sp->last_improved >= pop->def.stagnation/sp->last_improved > pop->def.stagnation/' \
    "stagnation a generation late"
mutant N4 neat.c 's/        elites = size > def->elitism_min_size;/        elites = size > def->elitism_min_size \&\& 0;/' \
    "no elitism"
mutant N5 neat.c 's/share\[s\] = sum \/ sp->n_members;/share[s] = sum;/' \
    "no fitness sharing"
mutant N6 neat.c 's/if (frac\[i\] > frac\[best\])/if (frac[i] >= frac[best])/' \
    "remainder ties go to the higher index"
mutant N7 neat.c 's/def->c1 \* excess \/ n/def->c2 * excess \/ n/' \
    "excess genes weighted by c2"
mutant N8 neat.c 's/larger >= def->normalize_min_genes/larger > def->normalize_min_genes/' \
    "size normalisation a gene late"
mutant N9 neat.c 's/^\( *\)pop->compat_threshold)$/\1pop->compat_threshold * 2)/' \
    "speciation threshold doubled"
mutant N10 neat.c 's/g->fitness = fitness \/ trials;/g->fitness = fitness;/' \
    "trial fitnesses summed, not averaged"
mutant N11 neat.c 's/if (!pop->has_champion || best->fitness > pop->champion->fitness)/if (!pop->has_champion)/' \
    "population champion never replaced"
mutant N12 neat.c 's/def->survival_threshold \* members - 1e-9/(def->survival_threshold + 1.0) * members - 1e-9/' \
    "every member may be a parent"
mutant N13 neat.c 's/trial.trial = k % e->trials;/trial.trial = 0;/' \
    "every epoch of a generation gets the same layout"
mutant N14 neat.c 's/pop->rng.s\[k\] = (uint64_t)r\[k\];/(void)r[k];/' \
    "a read population keeps a fresh random state"
mutant N15 neat.c 's/sp->last_improved = last;/sp->last_improved = 0 * last;/' \
    "a read population forgets when its species improved"

mutant M1 mutation.c 's/return w < def->weight_min ? def->weight_min : w > def->weight_max ? def->weight_max : w;/(void)def; return w;/' \
    "weight bounds not enforced"
mutant M2 mutation.c 's/return w < def->weight_min ? def->weight_min : w > def->weight_max ? def->weight_max : w;/return w < def->weight_max ? def->weight_max : w > def->weight_min ? def->weight_min : w;/' \
    "weight bounds swapped"
mutant M3 mutation.c 's/neatm_genome_add_conn(g, innov_in, src, node, clamp_weight(def, 1.0), 1, 0);/neatm_genome_add_conn(g, innov_in, src, node, w, 1, 0);/' \
    "add-node in-link takes the old weight"
mutant M4 mutation.c 's/^    g->enabled\[c\] = 0;$/    g->enabled[c] = 1;/' \
    "a split link stays enabled"
mutant M5 mutation.c 's/return g->enabled\[c\] \&\& !g->frozen\[c\] \&\& g->src\[c\] != 0;/return g->enabled[c] \&\& !g->frozen[c];/' \
    "links from the bias may be split"
mutant M6 mutation.c 's/(def->recurrent \&\& kind == NEATM_NODE_OUTPUT);/kind == NEATM_NODE_OUTPUT;/' \
    "links may start at an output"
mutant M7 mutation.c 's/a_fitter = a->fitness > b->fitness;/a_fitter = a->fitness < b->fitness;/' \
    "crossover takes the weaker parent's structure"
mutant M8 mutation.c 's/child->enabled\[i\] = !neatm_rng_chance(rng, def->disable_inherit);/child->enabled[i] = neatm_rng_chance(rng, def->disable_inherit);/' \
    "disabled genes re-enabled with p 0.75"
mutant M9 mutation.c 's/if (!structural \&\& neatm_rng_chance(rng, def->weight_mutation))/if (structural >= 0 \&\& neatm_rng_chance(rng, def->weight_mutation))/' \
    "weights also mutate after a structural mutation"
mutant M10 mutation.c 's/if (neatm_rng_chance(rng, def->initial_density))/if (1)/' \
    "start genomes always fully connected"
mutant M11 mutation.c 's/if (neatm_rng_chance(rng, def->weight_perturb))/if (!neatm_rng_chance(rng, def->weight_perturb))/' \
    "perturb and replace swapped"

mutant G1 genome_io.c 's/"%lld %d %d %a %d %d\\n"/"%lld %d %d %.6g %d %d\\n"/' \
    "weights written rounded"
mutant G2 genome_io.c 's/if (want != body_hash)/if (want != body_hash \&\& 0)/' \
    "genome checksum not checked"
mutant G3 genome_io.c 's/if (g->n_nodes \&\& g->node_id\[g->n_nodes - 1\] >= id)/if (0)/' \
    "node order not checked"
mutant G4 genome.c 's/if (g->node_kind\[s\] == NEATM_NODE_OUTPUT \&\& !recurrent)/if (0 \&\& !recurrent)/' \
    "links out of an output accepted"
mutant G5 genome.c 's/if (k < 0 || g->node_kind\[k\] != NEATM_NODE_INPUT || k == ground)/if (k < 0 || k == ground)/' \
    "a sensor may drive a non-input node"
mutant G5b morph_io.c 's/if (k < 0 || g->node_kind\[k\] != NEATM_NODE_INPUT)$/if (k < 0)/' \
    "a sensor may drive a non-input node (reader)"
mutant G6 genome_io.c 's/g->solved = solved != 0.0;/g->solved = 0;/' \
    "solved flag not read"

mutant W1 network.c 's/exp(-net->slope \* sum)/exp(-4.9 * sum)/' \
    "slope fixed at 4.9"
mutant W2 network.c 's/v\[0\] = net->bias;/v[0] = 0.0;/' \
    "bias input 0"
mutant W3 network.c 's/live\[c\] = g->enabled\[c\] \&\& /live[c] = /' \
    "disabled links count"
mutant W4 network.c 's/v\[net->output_slot\[o\]\] : 0.5;/v[net->output_slot[o]] : 0.0;/' \
    "unconnected-output fallback 0"
equivalent W4 "every output of an acyclic genome gets a slot (no in-link: in-degree 0)"

mutant S1 sim_motion.c 's/ly = w->def.max_step \* (out\[1\] - 0.5)/ly = w->def.max_step * (0.5 - 0.5)/' \
    "second motor output ignored"
mutant S2 sim_motion.c 's/lx = w->def.max_step \* (out\[0\] - 0.5), ly = w->def.max_step \* (out\[1\] - 0.5)/lx = w->def.max_step * (out[1] - 0.5), ly = w->def.max_step * (out[0] - 0.5)/' \
    "motor outputs swapped"
mutant S3 sim_motion.c 's/out\[k\] = isnan(out\[k\]) ? 0.5 : out\[k\] < 0.0 ? 0.0 : out\[k\] > 1.0 ? 1.0 : out\[k\];/out[k] = isnan(out[k]) ? 0.5 : out[k];/' \
    "motor outputs not clamped to [0, 1]"
mutant S4 sim_motion.c 's/^    me->hx = hx \/ len;.*$/    (void)len;/; s/^    me->hy = hy \/ len;$//' \
    "the heading does not turn (two wheel motors)"
mutant S4b sim_motion.c 's/double left = d \* (2.0 \* out\[0\] - 1.0), right = d \* (2.0 \* out\[1\] - 1.0);/double left = d * (2.0 * out[0] - 1.0), right = d * (2.0 * 0.5 - 1.0);/' \
    "the right wheel ignored (two wheel motors)"
mutant S4c sim_motion.c 's/double left = d \* (2.0 \* out\[0\] - 1.0), right = d \* (2.0 \* out\[1\] - 1.0);/double left = d * (2.0 * out[1] - 1.0), right = d * (2.0 * out[0] - 1.0);/' \
    "wheels swapped (two wheel motors)"
mutant S4e sim_blocks.c 's/if (s \* step >= 1e-6 \* step \&\& left < b->best_distance - 1e-9) {/if (s * step >= 1e-6 * step) {/' \
    "a pushed block may come straight back the way it slid (livelock)"
mutant S4f sim_blocks.c 's/    if (b->slide == 0) {$/    if (1) {/' \
    "the slide direction chosen afresh every step (livelock)"
mutant S4d sim_motion.c 's/double chord = half != 0.0 ? forward \* s \/ half : forward;/double chord = forward;/' \
    "the arc's chord taken as long as the arc"
mutant S5 sim_blocks.c 's/b->y - b->half >= d->zone_y0 \&\& b->y + b->half <= d->zone_y1;/b->y >= d->zone_y0 \&\& b->y <= d->zone_y1;/' \
    "a block half inside the zone counts as gathered"
mutant S6 sim_world.c 's/double bonus = f.all_gathered ? 20.0 \* (1.0 - (double)w->step \/ w->def.steps) : 0.0;/double bonus = 20.0 * (1.0 - (double)w->step \/ w->def.steps);/' \
    "time bonus without gathering everything"
mutant S7 sim_blocks.c 's/if (++r->waited > w->def.wait_for_help)/if (++r->waited >= w->def.wait_for_help)/' \
    "robots give up a step early"
mutant S8 sim_blocks.c 's/if (o->sticky_side >= 0 \&\& side_of(o, me->x, me->y) != o->sticky_side)/if (0)/' \
    "robots attach on any side"
mutant S9 sim_blocks.c 's/o->n_attached >= block_needed(w, o)/o->n_attached > block_needed(w, o)/' \
    "one robot more than needed may attach"
mutant S10 sim_motion.c 's/vx, vy, o->x, o->y, 2 \* r);/vx, vy, o->x, o->y, r);/' \
    "robots may overlap by a radius"
mutant S11 sim_world.c 's/return w->step >= w->def.steps || (w->n_blocks > 0 \&\& w->n_gathered == w->n_blocks) ||/return w->step >= w->def.steps ||/' \
    "a lifetime does not end when all is gathered"
mutant S12 sim_place.c 's/if (def->robots_in_zone || !disc_meets_zone(def, x, y, r))/if (def->robots_in_zone || !disc_meets_zone(def, x, y, r) || 1)/' \
    "robots placed in the zone"
mutant S13 sim_world.c 's/ss->range = m->range\[in->type\];/ss->range = m->range[0];/' \
    "every sensor has the IR range"
mutant S14 sim_world.c 's/double half = 0.5 \* m->fov\[in->type\];/double half = 0.5 * m->fov[0];/' \
    "every sensor has the IR field of view"

mutant E1 sensor_ultrasonic.c 's/return 1.0 - d \/ range;/return 1.0 - d;/' \
    "ultrasonic response ignores the range"
mutant E2 sensor_ir.c 's/double d0 = 0.05 \* range;/double d0 = 0.1 * range;/' \
    "IR saturation distance doubled"
mutant E3 sim_sensors.c 's/values\[n_sensors\] = in_zone ? 1.0 : 0.0;/values[n_sensors] = 0.0 * in_zone;/' \
    "ground sensor always 0"
mutant E4 sim_candidates.h 's/if (near_robots\[k\].index != self)/if (near_robots[k].index != self || 1)/' \
    "a robot sees itself"
mutant E4b sim_kernels.c 's/^        bound\[self\] = INFINITY;$/        (void)self;/' \
    "a robot sees itself (scanning all, portable)"
mutant E4c sim_kernels_avx2.c 's/^        bound\[self\] = INFINITY;$/        (void)self;/' \
    "a robot sees itself (scanning all, AVX2)"
mutant E5 sim_sensors.c 's/return near_wall ? cone_to_walls(c, w->def.width, w->def.height) : INFINITY;/return INFINITY * near_wall + INFINITY;/' \
    "walls unseen"

mutant P1 morph_genes.c 's/sensor->orientation = clamp(sensor->orientation + delta, -M_PI \/ 2, M_PI \/ 2);/sensor->orientation = sensor->orientation + delta;/' \
    "orientation not clamped"
mutant P2 morph_genes.c 's/g->body.fov\[type\] = clamp(g->body.fov\[type\] + delta, m->fov_min, m->fov_max);/g->body.fov[type] = g->body.fov[type] + delta;/' \
    "FOV not clamped"
mutant P3 morph_genes.c 's/ok = rim_distance(b, g->body.sensors\[s\].bearing) >= m->min_spacing;/ok = rim_distance(b, g->body.sensors[s].bearing) >= 0 * m->min_spacing;/' \
    "new sensors ignore the minimum spacing"
mutant P4 morph_genes.c 's/^    if (g->body.n_sensors <= 1)$/    if (g->body.n_sensors < 1)/' \
    "the last sensor may be removed"
mutant P5 morph_genes.c 's/return d > M_PI ? 2.0 \* M_PI - d : d;/return d;/' \
    "rim distance not folded past pi"
equivalent P5 "|wrapped bearing difference| <= pi already: the fold never applies"
mutant P6 morph_genes.c 's/m->c4 \* sb + m->c5 \* so/m->c5 * sb + m->c4 * so/' \
    "bearing and orientation coefficients swapped"
mutant P7 morph_genes.c 's/^        return NEATM_SENSOR_IR;$/        return NEATM_SENSOR_ULTRASONIC;/; s/^    return NEATM_SENSOR_ULTRASONIC;$/    return NEATM_SENSOR_IR;/' \
    "add_ir gives ultrasonic"
mutant P8 morph_genes.c 's/return neat_add_new_link(g, t, node, dst, clamp(w, def->weight_min, def->weight_max), 0);/return neat_add_new_link(g, t, node, dst, w, 0);/' \
    "new sensor link weights not clamped"
mutant P9 morph_genes.c 's/g->sensor_genes\[s\].node = 2 + s;/g->sensor_genes[s].node = 1 + s;/' \
    "fixed-body sensors name the wrong input nodes"

mutant T1 task_gathering.c 's/t->inputs\[0\] = sensors\[n - 1\];/t->inputs[n - 1] = sensors[n - 1];/; s/memcpy(t->inputs + 1, sensors,/memcpy(t->inputs, sensors,/' \
    "ground sensor not moved to network input 1"
mutant T2 task_gathering.c 's/(uint64_t)epoch);/(uint64_t)epoch * 0);/' \
    "layout seed ignores the epoch"
mutant T3 task_gathering.c 's/trial->generation, trial->trial);/trial->generation, 0 * trial->trial);/' \
    "evaluation uses epoch 0's layout every time"
mutant T4 task_gathering.c 's/gathering_lifetime_seeds(p, trial->run_seed, trial->generation, trial->trial);/gathering_lifetime_seeds(p, trial->run_seed + (uint64_t)trial->genome_index, trial->generation, trial->trial);/' \
    "layout depends on the genome index"
mutant T5 task_gathering.c 's/gathering_lifetime_seeds(p, trial->run_seed, trial->generation, trial->trial);/gathering_lifetime_seeds(p, trial->run_seed, 0 * trial->generation, trial->trial);/' \
    "layout ignores the generation"
mutant T6 task_gathering.c 's/e.fitness = f.normalized;/e.fitness = f.raw;/' \
    "fitness not normalised"

mutant X1 run_experiment.c 's/return g->fitness > than->fitness;/return g->fitness < than->fitness;/' \
    "run champion is the worst genome"
mutant X2 task_gathering.c 's/def->trials = p->epochs;/def->trials = 1;/' \
    "one lifetime per genome"
mutant X3 run_experiment.c 's/(rec->solved \&\& spec->stop_when_solved)/(rec->solved \&\& 0)/' \
    "stop_when_solved ignored"
mutant X4 run_experiment.c 's/rec->evaluations = j->evaluations + i + 1;/rec->evaluations = j->evaluations + i;/' \
    "evaluations to solve one short"
mutant X5 run_experiment.c 's/row->mean_fitness = sum \/ (n \* roles);/row->mean_fitness = sum;/' \
    "mean fitness is the sum"

mutant C1 util.c 's/} else if (neatm_fnv1a(NEATM_FNV_OFFSET, data, (size_t)(line - data)) != want) {/} else if (0 \&\& neatm_fnv1a(NEATM_FNV_OFFSET, data, (size_t)(line - data)) != want) {/' \
    "checkpoint and run.txt checksums not checked"
mutant C2 run_checkpoint.c 's/"record %d %lld %d %d %a %d %a %a\\n"/"record %d %lld %d %d %g %d %g %g\\n"/' \
    "run record checkpointed rounded"

current="" backup="" child=""
exec 3>&2 # the terminal, for a message from a trap run inside a redirected command
restore() {
    if [ -n "$current" ]; then
        cp "$backup" "$current" # a plain copy: a new mtime, so ninja rebuilds it
        current=""
    fi
}
# stop CODE: on a signal, end the build or test under way, restore the tree, exit.
stop() {
    [ -n "$child" ] && kill "$child" 2>/dev/null && wait "$child"
    restore
    echo "mutation: stopped, tree restored" >&3
    exit "$1"
}
trap restore EXIT
trap 'stop 130' INT
trap 'stop 143' TERM

# child COMMAND...: runs it in the background and waits, so that a signal is handled at once.
child() {
    "$@" &
    child=$!
    wait "$child"
    local rc=$?
    child=""
    return $rc
}

# apply INDEX: the mutant's change; fails if its expression no longer matches.
apply() {
    local file=${files[$1]}
    backup="$build/original.$(basename "$file")"
    cp "$file" "$backup"
    current=$file # only now: restore() copies back a complete backup
    sed -i -e "${exprs[$1]}" "$current"
    ! cmp -s "$current" "$backup"
}

# failing TESTS...: runs them and prints the names of those that fail.
failing() {
    child meson test -C "$build" --no-rebuild --num-processes 1 --timeout-multiplier 0.5 "$@" \
        >"$build/tests.out" 2>&1
    # " 3/13 neatm:unit / network  FAIL  0.77s": the name is the field before the status
    # (meson once printed " 3/13 network  FAIL", so the status is looked for, not counted to).
    awk '$1 ~ /^[0-9]+\/[0-9]+$/ {
        for (k = 2; k <= NF; k++)
            if ($k ~ /^(OK|FAIL|TIMEOUT|ERROR|SKIP|EXPECTEDFAIL|UNEXPECTEDPASS)$/) {
                if ($k == "FAIL" || $k == "TIMEOUT" || $k == "ERROR") print $(k - 1)
                break
            }
    }' "$build/tests.out"
}

dry_run=0
selected=()
for arg in "$@"; do
    if [ "$arg" = "--dry-run" ]; then dry_run=1; else selected+=("$arg"); fi
done
wanted() {
    [ ${#selected[@]} -eq 0 ] && return 0
    local s
    for s in "${selected[@]}"; do [ "$s" = "$1" ] && return 0; done
    return 1
}

mkdir -p "$build"
if [ "$dry_run" -eq 1 ]; then
    stale=0
    for i in "${!ids[@]}"; do
        wanted "${ids[$i]}" || continue
        apply "$i" || { echo "${ids[$i]}: does not apply (${files[$i]})"; stale=$((stale + 1)); }
        restore
    done
    echo "$stale mutants do not apply"
    exit $((stale > 0))
fi

if [ ! -f "$build/build.ninja" ]; then
    meson setup "$build" --buildtype=release >/dev/null || exit 1
fi
child ninja -C "$build" -j 2 >/dev/null || { echo "mutation: the unmutated tree does not build" >&2; exit 1; }
failing $fast_tests $slow_tests >"$build/baseline"
if [ -s "$build/baseline" ]; then
    echo "mutation: the unmutated tree fails its tests" >&2
    exit 1
fi

killed=0 survived=0 equivalents=0 broken=0 stale=0 survivors=""
printf '| %-4s | %-19s | %-52s | %-8s | %s\n' id file mutant result "killed by"
for i in "${!ids[@]}"; do
    wanted "${ids[$i]}" || continue
    result="" by=""
    if ! apply "$i"; then
        result="stale" && stale=$((stale + 1))
    elif ! child ninja -C "$build" -j 2 >"$build/mutant.log" 2>&1; then
        result="no build" && broken=$((broken + 1))
    else
        failing $fast_tests >"$build/killers"
        [ -s "$build/killers" ] || failing $slow_tests >"$build/killers"
        by=$(cat "$build/killers")
        if [ -n "$by" ]; then
            result="killed" && killed=$((killed + 1))
        elif [ -n "${why_equivalent[${ids[$i]}]:-}" ]; then
            result="equiv." && equivalents=$((equivalents + 1)) && by="(${why_equivalent[${ids[$i]}]})"
        else
            result="SURVIVED" && survived=$((survived + 1)) && survivors="$survivors ${ids[$i]}"
        fi
    fi
    restore
    printf '| %-4s | %-19s | %-52s | %-8s | %s\n' "${ids[$i]}" "${files[$i]#lib/}" "${whats[$i]}" \
        "$result" "$(echo $by)"
done
echo
echo "$((killed + survived + equivalents + broken + stale)) mutants: $killed killed," \
    "$survived survived, $equivalents equivalent, $broken did not build, $stale did not apply"
[ -n "$survivors" ] && echo "survivors:$survivors"
[ "$survived" -eq 0 ] && [ "$broken" -eq 0 ] && [ "$stale" -eq 0 ]
