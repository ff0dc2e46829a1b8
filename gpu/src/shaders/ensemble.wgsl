// The fixed-step rocking scheme of seisfe_gpu::Ensemble, one invocation per system.
// It mirrors src/scheme.rs statement by statement (same operations, same order), so that
// in f64 the two backends differ only by the rounding of sin and cos. Prepended by the
// host: `alias real = f64;` (or f32), the trig functions rsin, rcos, and bindings.wgsl.

struct Params {
    n: u32,          // number of systems
    k0: u32,         // first motion step of this dispatch
    k1: u32,         // one past the last
    substeps: u32,
    hist_every: u32,
    hist_len: u32,
    max_events: u32,
    newton: u32,
    row: u32,        // invocations per row of the 2D dispatch
    pad0: u32,
    pad1: u32,
    pad2: u32,
}

const NO_HISTORY: u32 = 0xffffffffu;

// Buffers 0-7 (bound in bindings.wgsl):
//   globals:      dt, h, g, rest_velocity
//   sys_real:     8 per system: p, alpha, r, uplift, overturn, 0, 0, 0
//   sys_u32:      2 per system: motion, history slot
//   motion_index: 2 per motion: offset, length
//   state:        8 per system: theta, omega, side, peak, peak_time, overturn_time, 0, 0
//   counts:       2 per system: impacts, overturned

// 2 per sample: theta, omega
@group(0) @binding(8) var<storage, read_write> hist: array<real>;

struct Y {
    th: real,
    om: real,
}

// The current piece: block constants, pivot, linear ground acceleration.
var<private> bp: real;
var<private> balpha: real;
var<private> ginv: real; // 1 / g
var<private> side: real;
var<private> a_l: real;
var<private> a_r: real;
var<private> hsub: real;

// The system's state.
var<private> y: Y;
var<private> peak: real;
var<private> peak_time: real;
var<private> overturn_time: real;
var<private> impacts: u32;
var<private> overturned: u32;

fn ag(tau: real) -> real {
    return a_l + (a_r - a_l) * (tau / hsub);
}

// Eq. 4.3, as seisfe_rocking::rigid::physics::rigid_block_accel.
fn f(v: Y, a: real) -> Y {
    let arg = balpha * side - v.th;
    return Y(v.om, -bp * bp * (rsin(arg) + a * ginv * rcos(arg)));
}

fn rk4(v: Y, tau: real, hh: real) -> Y {
    let half = 0.5 * hh;
    let a_mid = ag(tau + half);
    let k1 = f(v, ag(tau));
    let k2 = f(Y(v.th + half * k1.th, v.om + half * k1.om), a_mid);
    let k3 = f(Y(v.th + half * k2.th, v.om + half * k2.om), a_mid);
    let k4 = f(Y(v.th + hh * k3.th, v.om + hh * k3.om), ag(tau + hh));
    let h6 = hh / 6.0;
    return Y(
        v.th + h6 * (k1.th + 2.0 * k2.th + 2.0 * k3.th + k4.th),
        v.om + h6 * (k1.om + 2.0 * k2.om + 2.0 * k3.om + k4.om),
    );
}

struct Located {
    s: real,
    v: Y,
}

fn locate(y0: Y, tau: real, sl: real, yl: Y, sr: real, yr: Y, c: real) -> Located {
    var s = sl + (sr - sl) * ((c - yl.th) / (yr.th - yl.th));
    for (var it = 0u; it < P.newton; it++) {
        let v = rk4(y0, tau, s);
        if v.om != 0.0 {
            s -= (v.th - c) / v.om;
        }
        s = clamp(s, sl, sr);
    }
    return Located(s, rk4(y0, tau, s));
}

fn peak_at(th: real, t: real) {
    if abs(th) > peak {
        peak = abs(th);
        peak_time = t;
    }
}

fn extremum(t0: real, tau_a: real, ya: Y, tau_b: real, yb: Y) {
    if ya.om * yb.om < 0.0 {
        let s = (tau_b - tau_a) * (ya.om / (ya.om - yb.om));
        let v = rk4(ya, tau_a, s);
        peak_at(v.th, t0 + (tau_a + s));
    }
    peak_at(yb.th, t0 + tau_b);
}

fn uplift_side(a: real) -> real {
    return select(real(1.0), real(-1.0), a > 0.0);
}

fn substep(r: real, uplift: real, overturn: real, rest_velocity: real, t0: real) {
    let h = hsub;
    var tau: real = 0.0;
    var events = 0u;
    loop {
        if side == 0.0 {
            let a0 = ag(tau);
            if abs(a0) > uplift {
                side = uplift_side(a0);
            } else if abs(a_r) > uplift {
                let edge = select(-uplift, uplift, a_r > 0.0);
                tau += (h - tau) * ((edge - a0) / (a_r - a0));
                side = uplift_side(a_r);
            } else {
                return;
            }
            y = Y(0.0, 0.0);
        }
        let hh = h - tau;
        if hh <= 0.0 {
            return;
        }
        let y0 = y;
        let y1 = rk4(y0, tau, hh);
        let ov = side * overturn;
        if side * y1.th >= overturn {
            let l = locate(y0, tau, 0.0, y0, hh, y1, ov);
            peak_at(l.v.th, t0 + (tau + l.s));
            overturned = 1u;
            overturn_time = t0 + (tau + l.s);
            y = l.v;
            return;
        }
        // The end of the piece that brackets a crossing of theta = 0: its end, or the
        // instant omega = 0 where the block turns back (two impacts inside one step).
        var cross = side * y1.th < 0.0;
        var yb = y1;
        var hb = hh;
        if !cross && y0.om * y1.om < 0.0 && side * y0.om < 0.0 {
            let s = hh * (y0.om / (y0.om - y1.om));
            let ym = rk4(y0, tau, s);
            if side * ym.th < 0.0 {
                cross = true;
                yb = ym;
                hb = s;
            }
        }
        if cross {
            // Left end of the bracket: the start, or where the block turned back when the
            // piece starts on theta = 0 (just after an impact, the start is a root too).
            var sl: real = 0.0;
            var yl = y0;
            if side * y0.th <= 0.0 && y0.om * yb.om < 0.0 {
                let s = hb * (y0.om / (y0.om - yb.om));
                let ym = rk4(y0, tau, s);
                if side * ym.th > 0.0 {
                    sl = s;
                    yl = ym;
                }
            }
            let l = locate(y0, tau, sl, yl, hb, yb, 0.0);
            extremum(t0, tau, y0, tau + l.s, l.v);
            tau += l.s;
            impacts += 1u;
            events += 1u;
            let w = r * l.v.om;
            if events >= P.max_events {
                side = 0.0;
                y = Y(0.0, 0.0);
                return;
            }
            if abs(w) < rest_velocity {
                side = 0.0;
                y = Y(0.0, 0.0);
            } else {
                side = -side;
                y = Y(0.0, w);
            }
            continue;
        }
        extremum(t0, tau, y0, h, y1);
        y = y1;
        return;
    }
}

fn write_history(slot: u32, sample: u32) {
    let at = 2u * (slot * P.hist_len + sample);
    hist[at] = y.th;
    hist[at + 1u] = y.om;
}

@compute @workgroup_size(64)
fn ensemble(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * P.row;
    if i >= P.n {
        return;
    }
    let dt = globals[0];
    hsub = globals[1];
    ginv = 1.0 / globals[2];
    let rest_velocity = globals[3];
    bp = sys_real[8u * i];
    balpha = sys_real[8u * i + 1u];
    let r = sys_real[8u * i + 2u];
    let uplift = sys_real[8u * i + 3u];
    let overturn = sys_real[8u * i + 4u];
    let motion = sys_u32[2u * i];
    let slot = sys_u32[2u * i + 1u];
    let offset = motion_index[2u * motion];
    let len = motion_index[2u * motion + 1u];

    y = Y(state[8u * i], state[8u * i + 1u]);
    side = state[8u * i + 2u];
    peak = state[8u * i + 3u];
    peak_time = state[8u * i + 4u];
    overturn_time = state[8u * i + 5u];
    impacts = counts[2u * i];
    overturned = counts[2u * i + 1u];

    if P.k0 == 0u && slot != NO_HISTORY {
        write_history(slot, 0u);
    }
    let n = real(P.substeps);
    for (var k = P.k0; k < P.k1; k++) {
        if overturned == 0u {
            var a0: real = 0.0;
            var a1: real = 0.0;
            if k + 1u < len {
                a0 = accel[offset + k];
                a1 = accel[offset + k + 1u];
            }
            for (var j = 0u; j < P.substeps; j++) {
                let fl = real(j) / n;
                let fr = real(j + 1u) / n;
                let t0 = real(k) * dt + real(j) * hsub;
                a_l = a0 + (a1 - a0) * fl;
                a_r = a0 + (a1 - a0) * fr;
                substep(r, uplift, overturn, rest_velocity, t0);
                if overturned != 0u {
                    break;
                }
            }
        }
        if slot != NO_HISTORY && (k + 1u) % P.hist_every == 0u {
            write_history(slot, (k + 1u) / P.hist_every);
        }
    }

    state[8u * i] = y.th;
    state[8u * i + 1u] = y.om;
    state[8u * i + 2u] = side;
    state[8u * i + 3u] = peak;
    state[8u * i + 4u] = peak_time;
    state[8u * i + 5u] = overturn_time;
    counts[2u * i] = impacts;
    counts[2u * i + 1u] = overturned;
}
