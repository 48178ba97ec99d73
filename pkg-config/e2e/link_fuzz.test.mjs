//! Seeded fuzz tests of the page's readers of a user's input, in Node (issues 14 and 28): a few thousand mutated share links — the case's values set to edge values and wrong types, arrays grown, deep nesting, the compressed bytes flipped or cut, the base64 text damaged, the version changed, deflate bombs — through web/js/share.js's decodeCaseHash and the wasm engine's validate_case / estimate_json; mutated polar files through the wasm parse_polar; sweep specs through the wasm sweep_values / sweep_point_case; and each finding as a regression test named after its behaviour.
//
// Asserted for every link: decoding ends within 2 s (no hang) and either throws a
// ShareLinkError with a short message for people (never another error) or gives an
// object; the engine then refuses it with at most 21 errors, each naming a field in one
// short line, or accepts it within the combined limits (2 GB, one day, a million steps).
// Deterministic (mulberry32, fixed seed); LINK_FUZZ_SEED / LINK_FUZZ_INPUTS explore more.
import { test } from "node:test";
import assert from "node:assert/strict";
import { readFileSync } from "node:fs";
import { deflateRawSync } from "node:zlib";
import path from "node:path";
import { fileURLToPath } from "node:url";
import { MAX_CASE_BYTES, MAX_NESTING, MAX_VALUE_CHARS, ShareLinkError, decodeCaseHash, shown } from "../../web/js/share.js";

const ROOT = path.join(path.dirname(fileURLToPath(import.meta.url)), "..", "..");
const SEED = Number(process.env.LINK_FUZZ_SEED ?? 14);
const INPUTS = Number(process.env.LINK_FUZZ_INPUTS ?? 3000);
const POLAR_INPUTS = 1000;
const SWEEP_INPUTS = 400;

function mulberry32(a) {
  return () => {
    a |= 0;
    a = (a + 0x6d2b79f5) | 0;
    let t = Math.imul(a ^ (a >>> 15), 1 | a);
    t = (t + Math.imul(t ^ (t >>> 7), 61 | t)) ^ t;
    return ((t ^ (t >>> 14)) >>> 0) / 4294967296;
  };
}

const ODD = [0, -0, 5e-324, 1e-300, 1e-17, 1e-10, 0.003, 0.01, 0.5, 1, 2, 3, 12, 13, 30, 45, 128, 200, 201, 1e6, 4294967296, 1e300, -1, -2, null, true, "", "usll", "free", [], {}, "z".repeat(1001)];

function paths(v, at = [], out = []) {
  out.push(at);
  if (v && typeof v === "object") for (const [k, x] of Object.entries(v)) paths(x, [...at, k], out);
  return out;
}

function hashOf(json, v = 1) {
  return `#v=${v}&c=${deflateRawSync(Buffer.from(json)).toString("base64url")}`;
}

/** One mutated link and what was done to it. */
function mutatedLink(rand, bases) {
  const pick = (xs) => xs[Math.floor(rand() * xs.length)];
  const obj = structuredClone(pick(bases));
  const what = [];
  for (let n = 1 + Math.floor(rand() * 3); n > 0; n--) {
    const p = pick(paths(obj));
    if (p.length === 0) continue;
    const parent = p.slice(0, -1).reduce((o, k) => o?.[k], obj);
    if (!parent || typeof parent !== "object") continue;
    const k = p[p.length - 1];
    const r = rand();
    if (r < 0.6) {
      parent[k] = structuredClone(pick(ODD));
      what.push(`${p.join(".")} = ${JSON.stringify(parent[k])?.slice(0, 30)}`);
    } else if (r < 0.75) {
      delete parent[k];
      what.push(`delete ${p.join(".")}`);
    } else if (Array.isArray(parent[k]) && parent[k].length) {
      const times = pick([3, 50, 2000]);
      parent[k] = Array.from({ length: times * parent[k].length }, (_, i) => parent[k][i % parent[k].length]);
      what.push(`grow ${p.join(".")} x${times}`);
    } else if (typeof parent[k] === "number") {
      parent[k] *= pick([1e-6, 0.5, 2, 1e3, 1e9]);
      what.push(`scale ${p.join(".")}`);
    }
  }
  let hash = hashOf(JSON.stringify(obj));
  const r = rand();
  if (r < 0.1) {
    const bytes = Buffer.from(hash.split("&c=")[1], "base64url");
    bytes[Math.floor(rand() * bytes.length)] ^= 1 << Math.floor(rand() * 8);
    hash = `#v=1&c=${bytes.toString("base64url")}`;
    what.push("compressed bit flipped");
  } else if (r < 0.15) {
    hash = hash.slice(0, Math.floor(rand() * hash.length));
    what.push("cut");
  } else if (r < 0.2) {
    const i = 7 + Math.floor(rand() * (hash.length - 7));
    hash = hash.slice(0, i) + pick(["%", "=", "+", "/", "&", "#", "é"]) + hash.slice(i + 1);
    what.push("character replaced");
  } else if (r < 0.23) {
    hash = hash.replace("v=1", pick(["v=2", "v=", "v=01", "v=1e0", "x=1"]));
    what.push("version changed");
  } else if (r < 0.235) {
    // Deep nesting: a member of the case holds nested arrays (a short link; Node's
    // JSON.stringify threw RangeError at about 4,000 levels before the decoder refused it).
    const depth = pick([MAX_NESTING - 2, MAX_NESTING, 4000]);
    hash = hashOf(JSON.stringify({ ...obj, name: "" }).replace('"name":""', `"name":${"[".repeat(depth)}${"]".repeat(depth)}`));
    what.push(`name nested ${depth} deep`);
  } else if (r < 0.25) {
    // A deflate bomb: a long run of one character compresses about 1000:1.
    const size = pick([MAX_CASE_BYTES - 2000, MAX_CASE_BYTES + 1, 5_000_000]);
    hash = hashOf(JSON.stringify({ ...obj, name: "x".repeat(size) }));
    what.push(`bomb of ${size} bytes`);
  }
  return { hash, what: what.join("; ") };
}

function loadEngine() {
  return import(path.join(ROOT, "web", "pkg", "ullt.js")).then((pkg) => {
    pkg.initSync({ module: readFileSync(path.join(ROOT, "web", "pkg", "ullt_bg.wasm")) });
    return pkg;
  });
}

/** How deep arrays and objects nest in `v` (stops counting past `limit`). */
function depthOf(v, limit = MAX_NESTING + 1) {
  if (v === null || typeof v !== "object" || limit === 0) return 0;
  let deepest = 0;
  for (const x of Object.values(v)) deepest = Math.max(deepest, depthOf(x, limit - 1));
  return 1 + deepest;
}

function withTimeout(promise, ms, label) {
  let timer;
  return Promise.race([promise.finally(() => clearTimeout(timer)), new Promise((_, reject) => { timer = setTimeout(() => reject(new Error(`hang: ${label}`)), ms); })]);
}

test("mutated share links are refused cleanly or accepted within the limits", { timeout: 120_000 }, async () => {
  const pkg = await loadEngine();
  const bases = [];
  for (const p of JSON.parse(pkg.presets_json())) {
    bases.push(p.case);
    const small = structuredClone(p.case);
    Object.assign(small.solver, p.case.kind === "rotor" ? { sections: 5, azimuth_step_deg: 30, revolutions: 1, wake_revolutions: 1 } : { sections: 5, steps: 6 });
    bases.push(small);
  }
  const rand = mulberry32(SEED);
  const t0 = Date.now();
  const counts = { linkRefused: 0, caseRefused: 0, accepted: 0 };
  for (let n = 0; n < INPUTS; n++) {
    const { hash, what } = mutatedLink(rand, bases);
    const label = `link ${n} (seed ${SEED}): ${what}`;
    let obj;
    try {
      obj = await withTimeout(decodeCaseHash(hash), 2000, label);
    } catch (e) {
      assert.ok(e instanceof ShareLinkError, `${label}: ${e?.stack ?? e}`);
      assert.ok(e.message.length > 0 && e.message.length < 400, `${label}: ${e.message}`);
      counts.linkRefused++;
      continue;
    }
    assert.ok(depthOf(obj) <= MAX_NESTING, `${label}: decoded an object nested over ${MAX_NESTING} deep`);
    const json = JSON.stringify(obj);
    const verdict = JSON.parse(pkg.validate_case(json));
    if (!verdict.ok) {
      counts.caseRefused++;
      assert.ok(verdict.errors.length >= 1 && verdict.errors.length <= 21, `${label}: ${verdict.errors.length} errors`);
      for (const e of verdict.errors) {
        assert.ok(e.field && e.message && !e.message.includes("\n") && e.message.length < 600, `${label}: ${JSON.stringify(e).slice(0, 300)}`);
      }
      continue;
    }
    counts.accepted++;
    const est = JSON.parse(pkg.estimate_json(json));
    assert.ok(est.run.memory_bytes <= 2e9 && est.run.seconds <= 86400, `${label}: ${JSON.stringify(est.run)}`);
    for (const m of Object.values(est.models)) assert.ok(m.steps >= 1 && m.steps <= 1_000_000, `${label}: ${m.steps} steps`);
  }
  const s = (Date.now() - t0) / 1000;
  console.log(`${INPUTS} links in ${s.toFixed(1)} s: ${JSON.stringify(counts)}`);
  assert.ok(counts.linkRefused > 50 && counts.caseRefused > 50 && counts.accepted > 50, JSON.stringify(counts));
  assert.ok(s < 60, `took ${s} s`);
});

/** A 300-digit number, as a mutated polar or range may hold. */
const LONG_NUMBER = `1${"0".repeat(299)}`;

/**
 * True when no word of `message` is longer than the engine's quoting rule lets a piece of
 * input be (MAX_VALUE_CHARS, with its quotes and `…`): a 300-digit number or a
 * 15,000-value list quoted whole fails.
 */
function quotesShort(message) {
  return message.split(/\s+/).every((w) => Array.from(w).length <= MAX_VALUE_CHARS + 4);
}

/** One mutation of a polar file's text, and what was done. */
function mutatedPolar(rand, bases) {
  const pick = (xs) => xs[Math.floor(rand() * xs.length)];
  const lines = pick(bases).split("\n");
  const i = Math.floor(rand() * lines.length);
  const r = rand();
  let what;
  if (r < 0.45) {
    const sep = lines[i].includes(",") ? "," : " ";
    const words = lines[i].split(sep).filter((w) => w !== "");
    const word = rand() < 0.1 ? LONG_NUMBER : pick(["", "nan", "inf", "1e999", "-0", "181", "-180", "3.0001", "-5.1", "abc", "0x10", "1e300", ";", "alpha"]);
    if (words.length) words[Math.floor(rand() * words.length)] = word;
    lines[i] = words.join(sep);
    what = `line ${i + 1} word = ${word.slice(0, 20)}`;
  } else if (r < 0.6) {
    lines.splice(i, 1);
    what = `delete line ${i + 1}`;
  } else if (r < 0.75) {
    const times = pick([1, 2, 1200]);
    lines.splice(i, 0, ...Array(times).fill(lines[i]));
    what = `repeat line ${i + 1} x${times}`;
  } else if (r < 0.85) {
    lines.length = Math.floor(rand() * (lines.length + 1));
    what = `cut after line ${lines.length}`;
  } else {
    const at = Math.floor(rand() * (lines[i].length + 1));
    const piece = pick(["#", ",", "-", "e", "\u0000", "ü", "\r"]);
    lines[i] = lines[i].slice(0, at) + piece + lines[i].slice(at);
    what = `insert ${JSON.stringify(piece)} in line ${i + 1}`;
  }
  return { text: lines.join("\n"), what };
}

test("mutated polar files are refused naming the line or read whole (wasm parse_polar)", { timeout: 60_000 }, async () => {
  const pkg = await loadEngine();
  const dir = path.join(ROOT, "tests", "data", "polars");
  const bases = ["NACA 0012_T1_Re1.000_M0.00_N6.0.txt", "CLARK Y AIRFOIL_T1_Re0.500_M0.00_N7.0.txt"].map((f) => readFileSync(path.join(dir, f), "utf8"));
  // The shipped polars' tables (the polar sets by Reynolds number in the same list carry no
  // table of their own: their files are the XFLR5 ones under tests/data/polars).
  for (const p of JSON.parse(pkg.shipped_polars_json()).filter((p) => p.polar_alpha_deg_cl_cd)) {
    bases.push(`alpha_deg,cl,cd\n${p.polar_alpha_deg_cl_cd.map((r) => r.join(",")).join("\n")}\n`);
  }
  const rand = mulberry32(SEED + 1);
  const t0 = Date.now();
  const counts = { read: 0, refused: 0 };
  for (let n = 0; n < POLAR_INPUTS; n++) {
    const { text, what } = mutatedPolar(rand, bases);
    const label = `polar ${n} (seed ${SEED}): ${what}`;
    const v = JSON.parse(pkg.parse_polar(text));
    if (!v.ok) {
      counts.refused++;
      assert.ok(v.line >= 0 && v.line <= text.split("\n").length + 1, `${label}: line ${v.line}`);
      assert.ok(v.message && !v.message.includes("\n") && v.message.length < 400, `${label}: ${String(v.message).slice(0, 500)}`);
      assert.ok(quotesShort(v.message), `${label}: quotes a long piece of the file: ${v.message.slice(0, 400)}`);
      continue;
    }
    counts.read++;
    const rows = v.polar.polar_alpha_deg_cl_cd;
    assert.ok(rows.length >= 2 && rows.length <= 1000, `${label}: ${rows.length} rows`);
    for (let k = 0; k < rows.length; k++) {
      const [a, cl, cd] = rows[k];
      assert.ok(a >= -180 && a <= 180 && Math.abs(cl) <= 5 && cd > 0 && cd <= 3, `${label}: ${rows[k]}`);
      if (k > 0) assert.ok(a > rows[k - 1][0], `${label}: alpha not increasing`);
    }
  }
  const s = (Date.now() - t0) / 1000;
  console.log(`${POLAR_INPUTS} polar files in ${s.toFixed(1)} s: ${JSON.stringify(counts)}`);
  assert.ok(counts.read > 50 && counts.refused > 50, JSON.stringify(counts));
});

/** One sweep spec from pieces: a parameter name (good, bad, out-of-range index) and a range. */
function sweepSpec(rand) {
  const pick = (xs) => xs[Math.floor(rand() * xs.length)];
  const num = () => (rand() < 0.05 ? LONG_NUMBER : pick(["0", "-0", "1", "2", "0.5", "-1", "1e-9", "1e9", "1e300", "nan", "inf", "5e-324", "300", "abc", ""]));
  const r = rand();
  let range;
  if (r < 0.35) range = pick(["1", "2,4", "0:8:4", "0.5,1", "6", "3:5:1"]);
  else if (r < 0.55) range = `${num()}:${num()}:${num()}`;
  else if (r < 0.7) range = Array.from({ length: 1 + Math.floor(rand() * 4) }, num).join(",");
  else if (r < 0.8) range = Array(pick([1000, 1001, 15_000])).fill(num()).join(",");
  else if (r < 0.9) range = `0:${pick(["999", "1000", "1e9"])}:1`;
  else range = pick(["1:2", "1:2:3:4", ",", "::", "1,,2"]);
  const parameter = pick(["collective_deg", "collective_075r_deg", "rpm", "axial_speed_m_s", "j", "pitch[0].amplitude_deg", "flap[0].per_rev", "pitch[7].per_rev", "", "x", "p".repeat(5000)]);
  return { parameter, range };
}

test("mutated sweep specs are refused in one short line or give valid points (wasm sweep_values, sweep_point_case)", { timeout: 60_000 }, async () => {
  const pkg = await loadEngine();
  const cases = JSON.parse(pkg.presets_json()).map((p) => {
    const c = structuredClone(p.case);
    Object.assign(c.solver, c.kind === "rotor" ? { sections: 5, azimuth_step_deg: 30, revolutions: 1, wake_revolutions: 1 } : { sections: 5, steps: 6 });
    return JSON.stringify(c);
  });
  const rand = mulberry32(SEED + 2);
  const t0 = Date.now();
  const counts = { points: 0, refused: 0 };
  const refusedCleanly = (e, label) => {
    const m = String(e?.message ?? e);
    assert.ok(!m.includes("\n") && m.length > 0, `${label}: ${m.slice(0, 300)}`);
    assert.ok(quotesShort(m), `${label}: quotes a long piece of the spec: ${m.slice(0, 400)}`);
    // A point's refusal lists its case's errors (at most 21, each short).
    assert.ok(m.length < 400 || m.startsWith("point "), `${label}: a long message (${m.length} characters): ${m.slice(0, 300)}`);
    counts.refused++;
  };
  for (let n = 0; n < SWEEP_INPUTS; n++) {
    const { parameter, range } = sweepSpec(rand);
    const label = `spec ${n} (seed ${SEED}): ${parameter.slice(0, 30)}=${range.slice(0, 40)}`;
    let values;
    try {
      values = pkg.sweep_values(range);
    } catch (e) {
      refusedCleanly(e, label);
      continue;
    }
    assert.ok(values.length >= 1 && values.length <= 1000 && values.every(Number.isFinite), `${label}: ${values.length} values`);
    const caseJson = cases[Math.floor(rand() * cases.length)];
    for (const v of [values[0], values[values.length - 1]]) {
      try {
        const point = JSON.parse(pkg.sweep_point_case(caseJson, parameter, v));
        assert.equal(JSON.parse(pkg.validate_case(JSON.stringify(point))).ok, true, label);
        counts.points++;
      } catch (e) {
        if (e instanceof assert.AssertionError) throw e;
        refusedCleanly(e, label);
      }
    }
  }
  const s = (Date.now() - t0) / 1000;
  console.log(`${SWEEP_INPUTS} sweep specs in ${s.toFixed(1)} s: ${JSON.stringify(counts)}`);
  assert.ok(counts.points > 30 && counts.refused > 100, JSON.stringify(counts));
});

test("a link nested 4,000 deep is refused by the decoder, not by JSON.stringify", async () => {
  const hash = hashOf(`{"a":${"[".repeat(4000)}${"]".repeat(4000)}}`);
  assert.ok(hash.length < 100, `${hash.length} characters`);
  await assert.rejects(decodeCaseHash(hash), (e) => e instanceof ShareLinkError && /nests 4001 levels deep, over the 64/.test(e.message));
  // At the limit it decodes (and is then a case or not on its own merits).
  const atLimit = hashOf(`{"a":${"[".repeat(MAX_NESTING - 1)}${"]".repeat(MAX_NESTING - 1)}}`);
  await assert.rejects(decodeCaseHash(atLimit), (e) => e instanceof ShareLinkError && /schema_version/.test(e.message));
});

test("a link's messages quote its values by the engine's rule (60 characters, then the length)", async () => {
  const name = "ü".repeat(100);
  assert.equal(shown("x".repeat(MAX_VALUE_CHARS - 2)), JSON.stringify("x".repeat(MAX_VALUE_CHARS - 2)));
  assert.equal(shown(name), `${JSON.stringify(name).slice(0, MAX_VALUE_CHARS)}… (${Buffer.byteLength(JSON.stringify(name))} bytes)`);
  await assert.rejects(decodeCaseHash(hashOf(JSON.stringify({ schema_version: "z".repeat(15_000) }))), (e) => e instanceof ShareLinkError && e.message.length < 200 && e.message.includes("… (15002 bytes)"));
});
