/* A replay's lifetimes as one self-contained HTML page that animates them (no network, no
 * libraries): a title saying whose team it is, a legend of every colour, robots with heading
 * (and, when asked, sensor cones, every robot's outlined or one robot's filled, and trails),
 * blocks by type with their attached/needed count, the zone, a step counter and the running
 * fitness, with play, pause, speed, scrubbing and a choice of lifetime. */
#include "neatm/neatm.h"
#include "task_gathering.h"
#include "util.h"

#include <errno.h>
#include <math.h>
#include <string.h>

/* Frames kept per lifetime, and for the whole page: a 10000-step lifetime at every 10th step,
 * five of them in a few megabytes. */
#define MAX_FRAMES 1000
#define PAGE_FRAMES 5000
#define MIN_FRAMES 100

/* Robots: x, y, heading, holding a block (0/1). Blocks: x, y, then -1 once gathered, else
 * the robots attached now. */
static void write_frame(FILE *out, const neatm_world *w, int first)
{
    neatm_fitness f = neatm_world_fitness(w);
    neatm_fprintf(out, "%s{\"s\":%d,\"f\":%.5f,\"tp\":%.3f,\"r\":[", first ? "" : ",\n",
                  neatm_world_steps(w), f.normalized, f.task_performance);
    for (int i = 0; i < neatm_world_robot_count(w); i++) {
        neatm_robot_state r = neatm_world_robot(w, i);
        neatm_fprintf(out, "%s%.4f,%.4f,%.3f,%d", i ? "," : "", r.x, r.y, r.heading, r.block >= 0);
    }
    neatm_fprintf(out, "],\"b\":[");
    for (int k = 0; k < neatm_world_block_count(w); k++) {
        neatm_block_state b = neatm_world_block(w, k);
        neatm_fprintf(out, "%s%.4f,%.4f,%d", k ? "," : "", b.x, b.y, b.gathered ? -1 : b.attached);
    }
    neatm_fprintf(out, "]}");
}

/* A JSON string that is also safe inside a <script> element (no "</script>"). */
static void write_js_string(FILE *out, const char *s)
{
    fputc('"', out);
    for (const unsigned char *p = (const unsigned char *)s; *p; p++) {
        if (*p == '"' || *p == '\\')
            neatm_fprintf(out, "\\%c", *p);
        else if (*p < 0x20 || *p == '<' || *p == '>' || *p == '&')
            neatm_fprintf(out, "\\u%04x", *p);
        else
            fputc(*p, out);
    }
    fputc('"', out);
}

/* One lifetime, lived step by step as the replay lives it: its blocks' types, how many steps
 * a frame stands for, what the replay measured, and the frames. */
static int write_lifetime(FILE *out, const neatm_sim_def *d, const neatm_morphology *bodies,
                          int n_bodies, neatm_controller_fn controller, void *team,
                          gathering_seeds seeds, int frames, int first)
{
    neatm_world *w = neatm_world_create_team(d, bodies, n_bodies, seeds.layout, NULL);
    if (!w)
        return -1;
    neatm_world_seed_order(w, seeds.order);
    int stride = (d->steps + frames - 1) / frames;
    neatm_fprintf(out, "%s{\"stride\":%d,\"blocks\":[", first ? "" : ",\n", stride);
    for (int k = 0; k < neatm_world_block_count(w); k++)
        neatm_fprintf(out, "%s%d", k ? "," : "", neatm_world_block(w, k).type);
    neatm_fprintf(out, "],\"frames\":[\n");
    write_frame(out, w, 1);
    while (!neatm_world_done(w)) {
        neatm_world_step(w, controller, team);
        if (neatm_world_steps(w) % stride == 0 || neatm_world_done(w))
            write_frame(out, w, 0);
    }
    /* In the replay's own words (its "%.4g%% gathered"), so the two can be compared. */
    neatm_fprintf(out, "],\"gathered\":\"%.4g\"}", neatm_world_fitness(w).task_performance);
    neatm_world_destroy(w);
    return 0;
}

static const char page_head[] =
    "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    "<title>neatm replay</title>\n<style>\n"
    "body{font-family:sans-serif;margin:12px;background:#fafafa;color:#222}\n"
    "h1{font-size:17px;font-weight:600;margin:0 0 6px}\n"
    "#controls{margin:6px 0;display:flex;gap:12px;align-items:center;flex-wrap:wrap}\n"
    "#view{display:flex;gap:16px;align-items:flex-start}\n"
    "canvas{background:#fbfbf8;border:1px solid #444}\n"
    "#scrub{width:300px}\n"
    "#legend{list-style:none;margin:0;padding:0;font-size:13px;max-width:300px}\n"
    "#legend li{display:flex;align-items:center;gap:8px;margin:0 0 7px}\n"
    ".swatch{flex:none;display:inline-block;width:18px;height:18px;border:1px solid #888}\n"
    "</style></head><body>\n"
    "<h1 id=\"title\"></h1>\n"
    "<div id=\"controls\"><button id=\"play\">Pause</button>\n"
    "<label>speed <select id=\"speed\"><option value=\"1\">1x</option>"
    "<option value=\"2\">2x</option><option value=\"5\" selected>5x</option>"
    "<option value=\"20\">20x</option></select></label>\n"
    "<input id=\"scrub\" type=\"range\" min=\"0\" value=\"0\">\n"
    "<select id=\"lifetime\"></select>\n"
    "<label><input id=\"cones\" type=\"checkbox\"> sensor cones</label>\n"
    "<select id=\"cone_robot\"><option value=\"all\">every robot, outlined</option></select>\n"
    "<label><input id=\"trails\" type=\"checkbox\"> trails</label>\n"
    "<span id=\"status\" data-frames-drawn=\"0\">step 0</span></div>\n"
    "<div id=\"view\"><canvas id=\"world\" width=\"720\" height=\"720\"></canvas>\n"
    "<ul id=\"legend\"></ul></div>\n"
    "<script>\n\"use strict\";\n";

/* In pieces: C99 promises string literals of 4095 characters only. */
static const char *const page_script[] = {
    "const $ = id => document.getElementById(id);\n"
    "const canvas = $('world'), ctx = canvas.getContext('2d'), status = $('status');\n"
    "const scrub = $('scrub'), play = $('play'), speed = $('speed'), choice = $('lifetime');\n"
    "const cones = $('cones'), trails = $('trails'), cone_robot = $('cone_robot');\n"
    "const scale = canvas.width / Math.max(WORLD.width, WORLD.height);\n"
    "/* The types come from the library's tables (WORLD.block_types, WORLD.sensor_types); a\n"
    "   sensor names its type. */\n"
    "const BLOCKS = WORLD.block_types, SENSORS = WORLD.sensor_types;\n"
    "for (const s of WORLD.sensors) s.t = SENSORS.findIndex(t => t.name === s.type);\n"
    "/* A heterogeneous team (team.roles) lists each role's body: robot r has role r mod K. */\n"
    "const BODIES = WORLD.roles || [{sensors: WORLD.sensors, fov: WORLD.fov, range: WORLD.range}];\n"
    "for (const b of WORLD.roles || []) for (const s of b.sensors)\n"
    "  s.t = SENSORS.findIndex(t => t.name === s.type);\n"
    "const COLOR = {zone: '#cfe8cf', block: BLOCKS.map(t => t.colour),\n"
    "  gathered: '#2e7d32', robot: '#222222', holding: '#8a8a8a', heading: '#ffffff',\n"
    "  cone: SENSORS.map(t => t.colour), trail: '#7b52ae', chosen: '#000000'};\n"
    "const rgba = (hex, a) => 'rgba(' + [1, 3, 5].map(i => parseInt(hex.slice(i, i + 2), 16)) +\n"
    "  ',' + a + ')';\n"
    "const CONE_FILL = SENSORS.map(t => rgba(t.colour, t.fill));\n"
    "const CONE_EDGE = SENSORS.map(t => rgba(t.colour, t.edge));\n"
    "const TRAIL_STEPS = 500;\n"
    "/* A robot 0.004 across is under 3 pixels: drawn at least 10 across to be seen. */\n"
    "const R_TRUE = WORLD.radius * scale, R_DRAWN = Math.max(R_TRUE, 5);\n"
    "const X = x => x * scale, Y = y => canvas.height - y * scale;\n"
    "let life = 0, frame = 0, playing = true, drawn = 0, last = performance.now(), carry = 0;\n"
    "const view = new Map(location.hash.slice(1).split('&').map(p => p.split('=')));\n"
    "const plural = (n, word) => n + ' ' + word + (n === 1 ? '' : 's');\n"
    "const degrees = rad => (rad * 180 / Math.PI).toFixed(1) + '\\u00b0';\n"
    "function legend() {\n"
    "  const rows = [['zone', COLOR.zone, 'gathering zone']];\n"
    "  const names = BLOCKS.map(t => t.name);\n"
    "  for (let t = 0; t < BLOCKS.length; t++)\n"
    "    if (WORLD.counts[t] > 0)\n"
    "      rows.push(['block' + t, COLOR.block[t], plural(WORLD.counts[t], names[t] + ' block') +\n"
    "                 ', each needs ' + plural(WORLD.needed[t], 'robot') +\n"
    "                 '; the label is attached/needed']);\n"
    "  rows.push(['gathered', COLOR.gathered, 'outline: block gathered']);\n"
    "  rows.push(['robot', COLOR.robot,\n"
    "             plural(WORLD.robots, 'robot') + ', white line the heading' +\n"
    "             (BODIES.length > 1 ? '; robot r plays role r mod ' + BODIES.length : '') +\n"
    "             (R_DRAWN > R_TRUE ? ' (drawn ' + (R_DRAWN / R_TRUE).toFixed(1) +\n"
    "              'x their size)' : '')]);\n"
    "  rows.push(['holding', COLOR.holding, 'robot attached to a block']);\n"
    "  const kinds = SENSORS.map(t => t.label), keys = SENSORS.map(t => t.name);\n"
    "  for (let t = 0; t < SENSORS.length; t++) {\n"
    "    const text = BODIES.map((b, k) => {\n"
    "      const n = b.sensors.filter(s => s.t === t).length;\n"
    "      return (BODIES.length > 1 ? 'role ' + k + ': ' : '') +\n"
    "        plural(n, kinds[t] + ' cone') + ' a robot' + (n === 0 ? '' : ': FOV ' +\n"
    "        degrees(b.fov[t]) + ', range ' + Number(b.range[t].toPrecision(3)) +\n"
    "        ' (arena ' + WORLD.width + ' x ' + WORLD.height + ')') +\n"
    "        (n === 0 ? '' : '; outlined, a chosen robot\\'s filled');\n"
    "    });\n"
    "    if (BODIES.some(b => b.sensors.some(s => s.t === t)))\n"
    "      rows.push([keys[t], COLOR.cone[t], text.join('; ')]);\n"
    "  }\n"
    "  rows.push(['trail', COLOR.trail, 'trail: the last ' + TRAIL_STEPS + ' steps']);\n"
    "  for (const [key, color, text] of rows) {\n"
    "    const li = document.createElement('li'), swatch = document.createElement('span');\n"
    "    swatch.className = 'swatch';\n"
    "    swatch.dataset.key = key;\n"
    "    swatch.dataset.color = color;\n"
    "    swatch.style.background = color;\n"
    "    li.append(swatch, text);\n"
    "    $('legend').append(li);\n"
    "  }\n"
    "}\n",
    "/* Where the title, swatches and canvas are, for a test to find them in a screenshot. */\n"
    "function mark_places() {\n"
    "  for (const e of [$('title'), canvas, ...document.querySelectorAll('.swatch')]) {\n"
    "    const b = e.getBoundingClientRect(), inset = e === canvas ? 1 : 3;\n"
    "    e.dataset.rect = [b.x + inset, b.y + inset, b.width - 2 * inset, b.height - 2 * inset]\n"
    "      .map(v => v.toFixed(0)).join(',');\n"
    "  }\n"
    "}\n"
    "function title() {\n"
    "  const text = WORLD.source + ', generation ' + WORLD.generation + ', lifetime ' +\n"
    "    (life + 1) + ' of ' + WORLD.epochs + ', seed ' + WORLD.seed;\n"
    "  $('title').textContent = text;\n"
    "  document.title = 'neatm replay: ' + text;\n"
    "}\n"
    "/* Cones of long range cover the arena: every robot's are outlined, a chosen robot's\n"
    "   filled (and the robot ringed), so that blocks, zone and trails stay visible. */\n"
    "function draw_cones(x, y, th, body, filled) {\n"
    "  for (const s of body.sensors) {\n"
    "    const ax = x + WORLD.radius * Math.cos(th + s.bearing);\n"
    "    const ay = y + WORLD.radius * Math.sin(th + s.bearing);\n"
    "    const axis = th + s.bearing + s.orientation, half = body.fov[s.t] / 2;\n"
    "    ctx.beginPath();\n"
    "    ctx.moveTo(X(ax), Y(ay));\n"
    "    ctx.arc(X(ax), Y(ay), body.range[s.t] * scale, -(axis + half), -(axis - half));\n"
    "    ctx.closePath();\n"
    "    if (filled) {\n"
    "      ctx.fillStyle = CONE_FILL[s.t];\n"
    "      ctx.fill();\n"
    "    }\n"
    "    ctx.strokeStyle = CONE_EDGE[s.t];\n"
    "    ctx.lineWidth = 1;\n"
    "    ctx.stroke();\n"
    "  }\n"
    "}\n"
    "function draw_trail(L, i, robot) {\n"
    "  ctx.beginPath();\n"
    "  for (let j = Math.max(0, i - Math.ceil(TRAIL_STEPS / L.stride)); j <= i; j++)\n"
    "    ctx.lineTo(X(L.frames[j].r[4 * robot]), Y(L.frames[j].r[4 * robot + 1]));\n"
    "  ctx.strokeStyle = COLOR.trail;\n"
    "  ctx.lineWidth = 1.5;\n"
    "  ctx.stroke();\n"
    "}\n",
    "function draw(i) {\n"
    "  const L = LIFETIMES[life], F = L.frames[i];\n"
    "  ctx.clearRect(0, 0, canvas.width, canvas.height);\n"
    "  ctx.fillStyle = COLOR.zone;\n"
    "  ctx.fillRect(X(WORLD.zone[0]), Y(WORLD.zone[3]), (WORLD.zone[2] - WORLD.zone[0]) * scale,\n"
    "               (WORLD.zone[3] - WORLD.zone[1]) * scale);\n"
    "  /* Cones under the blocks and robots: what a cone covers stays in sight. */\n"
    "  const chosen = cone_robot.value === 'all' ? -1 : Number(cone_robot.value);\n"
    "  cone_robot.disabled = !cones.checked;\n"
    "  canvas.dataset.cones = !cones.checked ? 'none' : chosen < 0 ? 'outlined' :\n"
    "    'robot ' + chosen + ' filled';\n"
    "  for (let r = 0; r < WORLD.robots && cones.checked; r++)\n"
    "    if (chosen < 0 || chosen === r)\n"
    "      draw_cones(F.r[4 * r], F.r[4 * r + 1], F.r[4 * r + 2], BODIES[r % BODIES.length],\n"
    "                 chosen === r);\n"
    "  const labels = [];\n"
    "  ctx.font = '10px sans-serif';\n"
    "  ctx.textBaseline = 'bottom';\n"
    "  for (let k = 0; k < L.blocks.length; k++) {\n"
    "    const t = L.blocks[k], h = WORLD.sizes[t] / 2, x = F.b[3 * k], y = F.b[3 * k + 1];\n"
    "    const attached = F.b[3 * k + 2];\n"
    "    ctx.fillStyle = COLOR.block[t];\n"
    "    ctx.fillRect(X(x - h), Y(y + h), 2 * h * scale, 2 * h * scale);\n"
    "    ctx.lineWidth = attached < 0 ? 2.5 : 1;\n"
    "    ctx.strokeStyle = attached < 0 ? COLOR.gathered : '#555';\n"
    "    ctx.strokeRect(X(x - h), Y(y + h), 2 * h * scale, 2 * h * scale);\n"
    "    if (attached >= 0) {\n"
    "      const label = attached + '/' + WORLD.needed[t];\n"
    "      labels.push(label);\n"
    "      ctx.fillStyle = attached > 0 ? '#000' : '#555';\n"
    "      ctx.fillText(label, X(x + h) + 1, Y(y + h) + 1);\n"
    "    }\n"
    "  }\n"
    "  canvas.dataset.blockLabels = labels.join(' ');\n"
    "  for (let r = 0; r < WORLD.robots && trails.checked; r++)\n"
    "    draw_trail(L, i, r);\n"
    "  for (let r = 0; r < WORLD.robots; r++) {\n"
    "    const x = F.r[4 * r], y = F.r[4 * r + 1], th = F.r[4 * r + 2];\n"
    "    ctx.beginPath();\n"
    "    ctx.arc(X(x), Y(y), R_DRAWN, 0, 2 * Math.PI);\n"
    "    ctx.fillStyle = F.r[4 * r + 3] ? COLOR.holding : COLOR.robot;\n"
    "    ctx.fill();\n"
    "    ctx.beginPath();\n"
    "    ctx.moveTo(X(x), Y(y));\n"
    "    ctx.lineTo(X(x) + R_DRAWN * Math.cos(th), Y(y) - R_DRAWN * Math.sin(th));\n"
    "    ctx.strokeStyle = COLOR.heading;\n"
    "    ctx.lineWidth = 1.5;\n"
    "    ctx.stroke();\n"
    "    if (cones.checked && chosen === r) {\n"
    "      ctx.beginPath();\n"
    "      ctx.arc(X(x), Y(y), R_DRAWN + 3, 0, 2 * Math.PI);\n"
    "      ctx.strokeStyle = COLOR.chosen;\n"
    "      ctx.lineWidth = 2;\n"
    "      ctx.stroke();\n"
    "    }\n"
    "  }\n"
    "  drawn++;\n"
    "  status.dataset.framesDrawn = drawn;\n"
    "  status.textContent = 'step ' + F.s + ' of ' + WORLD.steps + ', gathered ' +\n"
    "    F.tp.toFixed(1) + '%, fitness ' + F.f.toFixed(3);\n"
    "  scrub.value = i;\n"
    "}\n",
    "function choose(k) {\n"
    "  life = k;\n"
    "  frame = 0;\n"
    "  carry = 0;\n"
    "  choice.value = k;\n"
    "  scrub.max = LIFETIMES[k].frames.length - 1;\n"
    "  title();\n"
    "  draw(frame);\n"
    "}\n"
    "function tick() {\n"
    "  const now = performance.now(), L = LIFETIMES[life];\n"
    "  if (playing) {\n"
    "    carry += (now - last) / 1000 * 100 * Number(speed.value); /* steps */\n"
    "    const advance = Math.floor(carry / L.stride);\n"
    "    if (advance > 0) {\n"
    "      carry -= advance * L.stride;\n"
    "      frame = Math.min(frame + advance, L.frames.length - 1);\n"
    "      if (frame === L.frames.length - 1) { playing = false; play.textContent = 'Play'; }\n"
    "      draw(frame);\n"
    "    }\n"
    "  }\n"
    "  last = now;\n"
    "}\n"
    "LIFETIMES.forEach((L, k) => choice.add(new Option('lifetime ' + (k + 1) + ': ' +\n"
    "                                                   L.gathered + '% gathered', k)));\n"
    "if (LIFETIMES.length < WORLD.epochs) {\n"
    "  const rest = new Option('(lifetimes ' + (LIFETIMES.length + 1) + ' to ' + WORLD.epochs +\n"
    "                          ' not kept)');\n"
    "  rest.disabled = true;\n"
    "  choice.add(rest);\n"
    "}\n"
    "choice.hidden = WORLD.epochs === 1;\n"
    "play.onclick = () => {\n"
    "  if (!playing && frame === LIFETIMES[life].frames.length - 1) frame = 0;\n"
    "  playing = !playing;\n"
    "  play.textContent = playing ? 'Pause' : 'Play';\n"
    "};\n"
    "scrub.oninput = () => { frame = Number(scrub.value); draw(frame); };\n"
    "choice.onchange = () => choose(Number(choice.value));\n"
    "cones.onchange = trails.onchange = cone_robot.onchange = () => draw(frame);\n"
    "window.addEventListener('error', e => { document.title = 'error: ' + e.message; });\n"
    "/* The view the address asks for: #paused&cones&robot=R&trails&lifetime=K&step=S */\n"
    "for (let r = 0; r < WORLD.robots; r++)\n"
    "  cone_robot.add(new Option('robot ' + r + ', filled', r));\n"
    "cones.checked = view.has('cones');\n"
    "const wanted = Number(view.get('robot')); /* a robot's number, else every robot's */\n"
    "if (view.get('robot') && Number.isInteger(wanted) && wanted >= 0 && wanted < WORLD.robots)\n"
    "  cone_robot.value = String(wanted);\n"
    "trails.checked = view.has('trails');\n"
    "legend();\n"
    "choose(Math.min(Math.max(Number(view.get('lifetime')) || 1, 1), LIFETIMES.length) - 1);\n"
    "if (view.has('step')) {\n"
    "  const L = LIFETIMES[life], s = Number(view.get('step')) || 0;\n"
    "  while (frame < L.frames.length - 1 && L.frames[frame + 1].s <= s) frame++;\n"
    "  draw(frame);\n"
    "}\n"
    "if (view.has('paused')) { playing = false; play.textContent = 'Play'; }\n"
    "mark_places();\n"
    "setInterval(tick, 40); /* timers, not animation frames: they also run in the background */\n"
    "</script></body></html>\n",
    NULL};

static int frames_per_lifetime(int lifetimes)
{
    int frames = PAGE_FRAMES / lifetimes;
    return frames > MAX_FRAMES ? MAX_FRAMES : frames < MIN_FRAMES ? MIN_FRAMES : frames;
}

/* The types from their tables, by name: "block_types" (a block's type is its index there)
 * with the arena's sizes, counts and robots needed per type; "sensor_types" (a sensor names
 * its type) with the body's FOV and range per type. */
static void write_list(FILE *out, const char *key, const double *v, int n, const char *format)
{
    neatm_fprintf(out, "\"%s\":[", key);
    for (int t = 0; t < n; t++) {
        fputs(t ? "," : "", out);
        neatm_fprintf(out, format, v[t]);
    }
    fputs("],", out);
}

static void write_types(FILE *out, const neatm_sim_def *d, const neatm_morphology *body)
{
    double sizes[NEATM_BLOCK_TYPES], counts[NEATM_BLOCK_TYPES], needed[NEATM_BLOCK_TYPES];
    for (int t = 0; t < NEATM_BLOCK_TYPES; t++) {
        sizes[t] = d->block_size[t];
        counts[t] = d->blocks[t];
        needed[t] = d->block_needed[t];
    }
    write_list(out, "sizes", sizes, NEATM_BLOCK_TYPES, "%g");
    write_list(out, "counts", counts, NEATM_BLOCK_TYPES, "%.0f");
    write_list(out, "needed", needed, NEATM_BLOCK_TYPES, "%.0f");
    write_list(out, "fov", body->fov, neatm_sensor_type_count(), "%.5f");
    write_list(out, "range", body->range, neatm_sensor_type_count(), "%.5f");
    neatm_fprintf(out, "\n\"block_types\":[");
    for (int t = 0; t < NEATM_BLOCK_TYPES; t++)
        neatm_fprintf(out, "%s{\"name\":\"%s\",\"colour\":\"%s\"}", t ? "," : "",
                      neatm_block_types(t)->name, neatm_block_types(t)->colour);
    neatm_fprintf(out, "],\"sensor_types\":[");
    for (int t = 0; t < neatm_sensor_type_count(); t++) {
        const neatm_sensor_type_info *i = neatm_sensor_types(t);
        neatm_fprintf(out, "%s{\"name\":\"%s\",\"label\":\"%s\",\"colour\":\"%s\",\"fill\":%g,"
                           "\"edge\":%g}",
                      t ? "," : "", i->name, i->label, i->colour, i->cone_fill, i->cone_edge);
    }
    fputs("]", out);
}

static void write_sensors(FILE *out, const neatm_morphology *body)
{
    neatm_fprintf(out, "\"sensors\":[");
    for (int s = 0; s < body->n_sensors; s++)
        neatm_fprintf(out, "%s{\"type\":\"%s\",\"bearing\":%.5f,\"orientation\":%.5f}",
                      s ? "," : "",
                      neatm_sensor_types(body->sensors[s].type)->name, body->sensors[s].bearing,
                      body->sensors[s].orientation);
    neatm_fprintf(out, "]");
}

/* The page of a team of n genomes: one is the homogeneous team; more are roles, robot i of
 * team[i % n], each role's body listed in WORLD.roles. */
static int replay_page(const neatm_spec *spec, const neatm_genome *const *team, int n,
                       uint64_t run_seed, int generation, const char *source, FILE *out,
                       neatm_status *status)
{
    if (!neatm_gathering_of(spec))
        return neatm_error(status, "the spec's task is not gathering");
    if (!out || n < 1 || n > NEATM_MAX_BODIES)
        return neatm_error(status, "no file to write the page to, or %d genomes (1 to %d)", n,
                           NEATM_MAX_BODIES);
    neatm_morphology bodies[NEATM_MAX_BODIES];
    for (int k = 0; k < n; k++) {
        if (neatm_replay_check(spec, team[k], status)) {
            if (n > 1)
                neatm_status_prefix(status, "role %d: ", k);
            return -1;
        }
        bodies[k] = neatm_genome_morphology(team[k]);
    }
    const neatm_sim_def *d = &neatm_gathering_of(spec)->sim;
    fputs(page_head, out);
    neatm_fprintf(out, "const WORLD = {\"source\":");
    write_js_string(out, source ? source : "a genome");
    /* The seed as a string: JavaScript numbers hold 53 bits. */
    neatm_fprintf(out, ",\"generation\":%d,\"seed\":\"%llu\",\"epochs\":%d,\n", generation,
                  (unsigned long long)run_seed, neatm_gathering_of(spec)->epochs);
    neatm_fprintf(out,
                  "\"width\":%g,\"height\":%g,\"zone\":[%g,%g,%g,%g],\"radius\":%g,\"steps\":%d,"
                       "\"robots\":%d,\n",
                  d->width, d->height, d->zone_x0, d->zone_y0, d->zone_x1, d->zone_y1,
                  d->robot_diameter / 2, d->steps, d->robots);
    write_types(out, d, &bodies[0]);
    fputc(',', out);
    write_sensors(out, &bodies[0]);
    if (n > 1) {
        neatm_fprintf(out, ",\n\"roles\":[");
        for (int k = 0; k < n; k++) {
            neatm_fprintf(out, "%s{", k ? "," : "");
            write_list(out, "fov", bodies[k].fov, neatm_sensor_type_count(), "%.5f");
            write_list(out, "range", bodies[k].range, neatm_sensor_type_count(), "%.5f");
            write_sensors(out, &bodies[k]);
            fputc('}', out);
        }
        fputc(']', out);
    }
    neatm_fprintf(out, "};\nconst LIFETIMES = [\n");
    int epochs = neatm_gathering_of(spec)->epochs;
    int lifetimes = epochs < NEATM_MAX_REPLAY_EPOCHS ? epochs : NEATM_MAX_REPLAY_EPOCHS;
    int frames = frames_per_lifetime(lifetimes), rc = 0;
    neatm_network *nets[NEATM_MAX_BODIES];
    gathering_replay_networks(spec, team, n, nets);
    gathering_roles roles;
    for (int k = 0; k < lifetimes && rc == 0; k++) {
        for (int r = 0; r < n; r++)
            neatm_network_reset(nets[r]); /* each lifetime without a past, as in evaluation */
        /* As evaluation drives a team (a homogeneous one is a team of one role). */
        gathering_roles_begin(&roles, nets, n, d->robots);
        rc = write_lifetime(out, d, bodies, n, gathering_roles_controller, &roles,
                            gathering_lifetime_seeds(neatm_gathering_of(spec), run_seed,
                                                     generation, k),
                            frames, k == 0);
        gathering_roles_end(&roles);
    }
    for (int k = 0; k < n; k++)
        neatm_network_destroy(nets[k]);
    neatm_fprintf(out, "];\n");
    for (const char *const *piece = page_script; *piece; piece++)
        fputs(*piece, out);
    if (rc || ferror(out))
        return neatm_status_set(status, NEATM_STATUS_IO, "cannot write the page: %s",
                                strerror(errno));
    return 0;
}

int neatm_replay_html(const neatm_spec *spec, const neatm_genome *g, uint64_t run_seed,
                      int generation, const char *source, FILE *out, neatm_status *status)
{
    return replay_page(spec, &g, 1, run_seed, generation, source, out, status);
}

int neatm_replay_team_html(const neatm_spec *spec, const neatm_genome *const *team, int n_roles,
                           uint64_t run_seed, int generation, const char *source, FILE *out,
                           neatm_status *status)
{
    return replay_page(spec, team, n_roles, run_seed, generation, source, out, status);
}
