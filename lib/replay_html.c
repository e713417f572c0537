/* One lifetime of a team as a self-contained HTML page that animates it (no network, no
 * libraries): robots with heading and sensor cones, blocks by type and state, the zone, a step
 * counter and the running fitness, with play, pause, speed and scrubbing. */
#include "neatm/neatm.h"
#include "task_gathering.h"
#include "util.h"

#include <math.h>
#include <string.h>

#define MAX_FRAMES 1000

static void write_frame(FILE *out, const neatm_world *w, int first)
{
    neatm_fitness f = neatm_world_fitness(w);
    fprintf(out, "%s{\"s\":%d,\"f\":%.5f,\"tp\":%.3f,\"r\":[", first ? "" : ",\n",
            neatm_world_steps(w), f.normalized, f.task_performance);
    for (int i = 0; i < neatm_world_robot_count(w); i++) {
        neatm_robot_state r = neatm_world_robot(w, i);
        fprintf(out, "%s%.5f,%.5f,%.4f,%d", i ? "," : "", r.x, r.y, r.heading, r.block >= 0);
    }
    fprintf(out, "],\"b\":[");
    for (int k = 0; k < neatm_world_block_count(w); k++) {
        neatm_block_state b = neatm_world_block(w, k);
        fprintf(out, "%s%.5f,%.5f,%d", k ? "," : "", b.x, b.y,
                b.gathered ? 2 : b.attached > 0 ? 1 : 0);
    }
    fprintf(out, "]}");
}

static const char page_head[] =
    "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n"
    "<title>neatm replay</title>\n<style>\n"
    "body{font-family:sans-serif;margin:12px;background:#fafafa;color:#222}\n"
    "#controls{margin:8px 0;display:flex;gap:12px;align-items:center;flex-wrap:wrap}\n"
    "canvas{background:#fbfbf8;border:1px solid #444}\n"
    "#scrub{width:420px}\n</style></head><body>\n"
    "<div id=\"controls\"><button id=\"play\">Pause</button>\n"
    "<label>speed <select id=\"speed\"><option value=\"1\">1x</option>"
    "<option value=\"2\">2x</option><option value=\"5\" selected>5x</option>"
    "<option value=\"20\">20x</option></select></label>\n"
    "<input id=\"scrub\" type=\"range\" min=\"0\" value=\"0\">\n"
    "<label><input id=\"cones\" type=\"checkbox\" checked> sensor cones</label>\n"
    "<span id=\"status\" data-frames-drawn=\"0\">step 0</span></div>\n"
    "<canvas id=\"world\" width=\"720\" height=\"720\"></canvas>\n"
    "<p id=\"legend\">zone green; blocks small / medium / large in yellow / orange / red, "
    "outlined green when gathered, dark when being pushed; IR cones red, ultrasonic blue</p>\n"
    "<script>\n\"use strict\";\n";

static const char page_script[] =
    "const canvas = document.getElementById('world'), ctx = canvas.getContext('2d');\n"
    "const status = document.getElementById('status'), scrub = document.getElementById('scrub');\n"
    "const play = document.getElementById('play'), speed = document.getElementById('speed');\n"
    "const cones = document.getElementById('cones');\n"
    "const scale = canvas.width / Math.max(WORLD.width, WORLD.height);\n"
    "const colors = ['#f2c14e', '#f78154', '#b33f62'];\n"
    "scrub.max = FRAMES.length - 1;\n"
    "let frame = 0, playing = true, drawn = 0, last = performance.now(), carry = 0;\n"
    "const X = x => x * scale, Y = y => canvas.height - y * scale;\n"
    "function draw(i) {\n"
    "  const F = FRAMES[i];\n"
    "  ctx.clearRect(0, 0, canvas.width, canvas.height);\n"
    "  ctx.fillStyle = '#cfe8cf';\n"
    "  ctx.fillRect(X(WORLD.zone[0]), Y(WORLD.zone[3]), (WORLD.zone[2] - WORLD.zone[0]) * scale,\n"
    "               (WORLD.zone[3] - WORLD.zone[1]) * scale);\n"
    "  for (let k = 0; k < WORLD.blocks.length; k++) {\n"
    "    const h = WORLD.sizes[WORLD.blocks[k]] / 2, x = F.b[3 * k], y = F.b[3 * k + 1];\n"
    "    const state = F.b[3 * k + 2];\n"
    "    ctx.fillStyle = colors[WORLD.blocks[k]];\n"
    "    ctx.fillRect(X(x - h), Y(y + h), 2 * h * scale, 2 * h * scale);\n"
    "    ctx.lineWidth = state === 2 ? 2.5 : 1;\n"
    "    ctx.strokeStyle = state === 2 ? '#2e7d32' : state === 1 ? '#000' : '#555';\n"
    "    ctx.strokeRect(X(x - h), Y(y + h), 2 * h * scale, 2 * h * scale);\n"
    "  }\n"
    "  const r = WORLD.radius;\n"
    "  for (let i = 0; i < WORLD.robots; i++) {\n"
    "    const x = F.r[4 * i], y = F.r[4 * i + 1], th = F.r[4 * i + 2];\n"
    "    for (const s of cones.checked ? WORLD.sensors : []) {\n"
    "      const ax = x + r * Math.cos(th + s.bearing), ay = y + r * Math.sin(th + s.bearing);\n"
    "      const axis = th + s.bearing + s.orientation;\n"
    "      ctx.beginPath();\n"
    "      ctx.moveTo(X(ax), Y(ay));\n"
    "      ctx.arc(X(ax), Y(ay), s.range * scale, -(axis + s.fov / 2), -(axis - s.fov / 2));\n"
    "      ctx.closePath();\n"
    "      ctx.fillStyle = s.type === 0 ? 'rgba(214,39,40,0.12)' : 'rgba(31,119,180,0.12)';\n"
    "      ctx.fill();\n"
    "    }\n"
    "    ctx.beginPath();\n"
    "    ctx.arc(X(x), Y(y), Math.max(2, r * scale), 0, 2 * Math.PI);\n"
    "    ctx.fillStyle = F.r[4 * i + 3] ? '#666' : '#222';\n"
    "    ctx.fill();\n"
    "    ctx.beginPath();\n"
    "    ctx.moveTo(X(x), Y(y));\n"
    "    ctx.lineTo(X(x + 3 * r * Math.cos(th)), Y(y + 3 * r * Math.sin(th)));\n"
    "    ctx.strokeStyle = '#d00';\n"
    "    ctx.lineWidth = 1.5;\n"
    "    ctx.stroke();\n"
    "  }\n"
    "  drawn++;\n"
    "  status.dataset.framesDrawn = drawn;\n"
    "  status.textContent = 'step ' + F.s + ' of ' + WORLD.steps + ', gathered ' +\n"
    "    F.tp.toFixed(1) + '%, fitness ' + F.f.toFixed(3);\n"
    "  scrub.value = i;\n"
    "}\n"
    "function tick() {\n"
    "  const now = performance.now();\n"
    "  if (playing) {\n"
    "    carry += (now - last) / 1000 * 10 * Number(speed.value);\n"
    "    const advance = Math.floor(carry);\n"
    "    if (advance > 0) {\n"
    "      carry -= advance;\n"
    "      frame = Math.min(frame + advance, FRAMES.length - 1);\n"
    "      if (frame === FRAMES.length - 1) { playing = false; play.textContent = 'Play'; }\n"
    "      draw(frame);\n"
    "    }\n"
    "  }\n"
    "  last = now;\n"
    "}\n"
    "play.onclick = () => {\n"
    "  if (!playing && frame === FRAMES.length - 1) frame = 0;\n"
    "  playing = !playing;\n"
    "  play.textContent = playing ? 'Pause' : 'Play';\n"
    "};\n"
    "scrub.oninput = () => { frame = Number(scrub.value); draw(frame); };\n"
    "cones.onchange = () => draw(frame);\n"
    "window.addEventListener('error', e => { document.title = 'error: ' + e.message; });\n"
    "draw(0);\n"
    "setInterval(tick, 40); /* timers, not animation frames: they also run in the background */\n"
    "</script></body></html>\n";

int neatm_replay_html(const neatm_spec *spec, const neatm_genome *g, uint64_t run_seed,
                      int generation, FILE *out)
{
    char err[200];
    if (!neatm_gathering_of(spec) || neatm_replay_check(g, err, sizeof err))
        return -1;
    neatm_morphology body = gathering_morphology(g);
    uint64_t seed = gathering_layout_seed(run_seed, generation, 0);
    const neatm_sim_def *d = &neatm_gathering_of(spec)->sim;
    neatm_world *w = neatm_world_create(d, &body, seed, err, sizeof err);
    if (!w)
        return -1;
    gathering_team team;
    team.net = neatm_network_compile(g, spec->neat.slope);
    fputs(page_head, out);
    fprintf(out, "const WORLD = {\"width\":%g,\"height\":%g,\"zone\":[%g,%g,%g,%g],"
                 "\"radius\":%g,\"steps\":%d,\"robots\":%d,\"sizes\":[%g,%g,%g],\"blocks\":[",
            d->width, d->height, d->zone_x0, d->zone_y0, d->zone_x1, d->zone_y1,
            d->robot_diameter / 2, d->steps, neatm_world_robot_count(w), d->block_size[0],
            d->block_size[1], d->block_size[2]);
    for (int k = 0; k < neatm_world_block_count(w); k++)
        fprintf(out, "%s%d", k ? "," : "", neatm_world_block(w, k).type);
    fprintf(out, "],\"sensors\":[");
    for (int s = 0; s < body.n_sensors; s++)
        fprintf(out, "%s{\"type\":%d,\"bearing\":%.5f,\"orientation\":%.5f,\"fov\":%.5f,"
                     "\"range\":%.5f}",
                s ? "," : "", body.sensors[s].type, body.sensors[s].bearing,
                body.sensors[s].orientation, body.fov[body.sensors[s].type],
                body.range[body.sensors[s].type]);
    fprintf(out, "]};\nconst FRAMES = [\n");
    int stride = (d->steps + MAX_FRAMES - 1) / MAX_FRAMES;
    write_frame(out, w, 1);
    while (!neatm_world_done(w)) {
        neatm_world_step(w, gathering_controller, &team);
        if (neatm_world_steps(w) % stride == 0 || neatm_world_done(w))
            write_frame(out, w, 0);
    }
    fprintf(out, "];\n");
    fputs(page_script, out);
    neatm_network_destroy(team.net);
    neatm_world_destroy(w);
    return ferror(out) ? -1 : 0;
}
