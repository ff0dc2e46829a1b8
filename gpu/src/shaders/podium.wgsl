// The fixed-step scheme of seisfe_gpu::PodiumEnsemble (the 3D wobbling podium of Section
// 4.4.3, Eq. 4.39-4.42), one invocation per podium. It mirrors src/podium/scheme.rs and
// the rocking crate's podium::physics statement by statement (same operations, same
// order; the podium's constants alpha, sin alpha, cos alpha, p^2, R come from the host,
// computed by the rocking crate's functions), so that in f64 the two backends differ only
// by the rounding of sin, cos and atan2. Prepended by the host: `alias real = f64;`, the
// trig functions rsin, rcos, bindings.wgsl and steps.wgsl.

const NO_MOTION: u32 = 0xffffffffu;
const MAX_PIECES: u32 = 20000u;
const PIECE_TOL: real = 1e-7;
const PI: real = 3.141592653589793;
const REST: u32 = 0u;
const NEAR: u32 = 1u;
const ROCK: u32 = 2u;

// Buffers (bound in bindings.wgsl; P.n is the number of podiums):
// globals: dt, h, rest_velocity
// sys_real: 16 per podium: gamma, g, alpha, sin alpha, cos alpha, p^2, R, band, omega
// floor, ratio, threshold, overturn, scale, 0, 0, 0
// sys_u32: 2 per podium: x motion, y motion (NO_MOTION: none)
// motion_index: 2 per motion: offset, length (into accel)
// state: 8 per podium: theta, theta', phi, phi', peak, peak time, overturn time, 0
// counts: 3 per podium: mode, impacts, overturned

alias S = vec4<real>; // theta, theta', phi, phi'

var<private> gm: real;
var<private> pg: real;
var<private> alpha: real;
var<private> sa: real;
var<private> ca: real;
var<private> p_hat_sq: real;
var<private> size: real;
var<private> band: real;
var<private> omega_floor: real;
var<private> ratio: real;
var<private> threshold: real;
var<private> overturn: real;
var<private> rest_velocity: real;

// The ground acceleration [x, y] linear over the RK4 step.
var<private> gl: vec2<real>;
var<private> gr: vec2<real>;
var<private> hsub: real;

var<private> y: S;
var<private> mode: u32;
var<private> peak: real;
var<private> peak_time: real;
var<private> overturn_time: real;
var<private> impacts: u32;
var<private> overturned: u32;

// atan2 in f64: Newton on x sin(phi) - y cos(phi) = 0 from the f32 builtin's value.
fn ratan2(yv: real, xv: real) -> real {
    var phi = real(atan2(f32(yv), f32(xv)));
    for (var i = 0; i < 3; i++) {
        let s = rsin(phi);
        let c = rcos(phi);
        phi -= (xv * s - yv * c) / (xv * c + yv * s);
    }
    return phi;
}

fn ground(tau: real) -> vec2<real> {
    let f = tau / hsub;
    return vec2<real>(gl.x + (gr.x - gl.x) * f, gl.y + (gr.y - gl.y) * f);
}

fn k_theta() -> real {
    let c = ca;
    return 4.0 / 3.0 * c * c - 1.25 * (1.0 - c * c) + 4.0 * gm * (2.0 * c * c - 1.0);
}

// Eq. 4.39 as podium::physics::theta_accel.
fn theta_accel(v: S, ag: vec2<real>) -> real {
    let th = v.x;
    let w_phi = v.w;
    let phi = v.z;
    let st = rsin(th);
    let ct = rcos(th);
    let a_par = (ag.x * rcos(phi) + ag.y * rsin(phi)) / pg;
    let a = alpha - th;
    let centrifugal = st * sa * sa * (4.0 * gm + 1.5)
        + ca * sa * (4.0 * gm + 1.0) * (1.0 + ct - 2.0 * ct * ct)
        + st * ct * k_theta();
    return -p_hat_sq * (rsin(a) + rcos(a) * a_par)
        + w_phi * w_phi * centrifugal * 12.0 / (48.0 * gm + 15.0 + ca * ca);
}

fn phi_inertia(th: real) -> real {
    let st = rsin(th);
    let ct = rcos(th);
    return k_theta() * st * st
        + (3.0 + 8.0 * gm) * (1.0 - ct) * sa * sa
        + 2.0 * sa * ca * st * (1.0 + 4.0 * gm) * (1.0 - ct);
}

fn phi_inertia_rate(th: real) -> real {
    let st = rsin(th);
    let ct = rcos(th);
    return (3.0 + 8.0 * gm) * sa * sa * st
        + 2.0 * k_theta() * st * ct
        + 2.0 * ca * sa * (1.0 + 4.0 * gm) * (2.0 * st * st + ct - 1.0);
}

// Eq. 4.40 as podium::physics::phi_accel.
fn phi_accel(v: S, ag: vec2<real>) -> real {
    let th = v.x;
    let w_th = v.y;
    let phi = v.z;
    let w_phi = v.w;
    let a = alpha;
    let rhs = (2.0 * gm + 1.0) * (sa + rsin(th - a)) * (ag.x * rsin(phi) - ag.y * rcos(phi)) / size;
    return (rhs - phi_inertia_rate(th) * w_phi * w_th) / phi_inertia(th);
}

// Eq. 4.41 as podium::physics::phi_rate_asymptotic.
fn phi_rate_asymptotic(w_th: real, phi: real, ag: vec2<real>) -> real {
    if w_th == 0.0 {
        return 0.0;
    }
    let k = (3.0 + 8.0 * gm) * sa * sa + 2.0 * k_theta();
    return (2.0 * gm + 1.0) * ca * (ag.x * rsin(phi) - ag.y * rcos(phi)) / (size * k * w_th);
}

fn band_rate(w_th: real, phi: real, ag: vec2<real>) -> real {
    if w_th == 0.0 {
        return 0.0;
    }
    let w = sign(w_th) * max(abs(w_th), omega_floor);
    return phi_rate_asymptotic(w, phi, ag);
}

fn rhs(md: u32, v: S, ag: vec2<real>) -> S {
    if md == REST {
        return S(0.0, 0.0, 0.0, 0.0);
    }
    if md == NEAR {
        let w_phi = band_rate(v.y, v.z, ag);
        let yy = S(v.x, v.y, v.z, w_phi);
        return S(v.y, theta_accel(yy, ag), w_phi, 0.0);
    }
    return S(v.y, theta_accel(v, ag), v.w, phi_accel(v, ag));
}

fn rk4(md: u32, v: S, tau: real, hh: real) -> S {
    let half = 0.5 * hh;
    let am = ground(tau + half);
    let k1 = rhs(md, v, ground(tau));
    let k2 = rhs(md, v + half * k1, am);
    let k3 = rhs(md, v + half * k2, am);
    let k4 = rhs(md, v + hh * k3, ground(tau + hh));
    return v + hh / 6.0 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

struct Piece {
    hh: real,
    v: S,
}

fn piece(md: u32, v: S, tau: real, rest: real) -> Piece {
    var hh = rest;
    loop {
        let y1 = rk4(md, v, tau, hh);
        if md == REST || hh <= rest / 4096.0 {
            return Piece(hh, y1);
        }
        let ym = rk4(md, v, tau, 0.5 * hh);
        let y2 = rk4(md, ym, tau + 0.5 * hh, 0.5 * hh);
        let err = abs(y1.x - y2.x) + hh * abs(y1.y - y2.y);
        if err <= PIECE_TOL * (band + abs(v.x)) {
            return Piece(hh, y1);
        }
        hh *= 0.5;
    }
    // not reached (the loop returns at hh <= rest / 4096); naga wants a final return
    return Piece(hh, rk4(md, v, tau, hh));
}

// The event functions, positive before their crossing: kind 0 the uplift excess
// threshold - |a_g(tau + s)|; kind 1 the level crossing (level, rising) of theta on
// re-integration from (tau, y0) in mode md.
fn event_value(kind: u32, md: u32, level: real, rising: bool, y0: S, tau: real, s: real) -> real {
    if kind == 0u {
        let a = ground(tau + s);
        return threshold - sqrt(a.x * a.x + a.y * a.y);
    }
    let th = rk4(md, y0, tau, s).x;
    if rising {
        return level - th;
    }
    return th - level;
}

// root.rs's illinois on event_value.
fn illinois(kind: u32, md: u32, level: real, rising: bool, y0: S, tau: real, lo: real, hi: real) -> real {
    var a = lo;
    var b = hi;
    var fa = event_value(kind, md, level, rising, y0, tau, a);
    var fb = event_value(kind, md, level, rising, y0, tau, b);
    var which = 0;
    for (var it = 0u; it < P.iterations; it++) {
        if fa == fb {
            break;
        }
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = event_value(kind, md, level, rising, y0, tau, c);
        if fc * fb > 0.0 {
            b = c;
            fb = fc;
            if which == -1 {
                fa *= 0.5;
            }
            which = -1;
        } else if fc * fa > 0.0 {
            a = c;
            fa = fc;
            if which == 1 {
                fb *= 0.5;
            }
            which = 1;
        } else {
            return c;
        }
    }
    if abs(fb) < abs(fa) {
        return b;
    }
    return a;
}

fn uplift(ag: vec2<real>) {
    y = S(0.0, 0.0, ratan2(-ag.y, -ag.x), 0.0);
    mode = NEAR;
}

fn peak_at(th: real, t: real) {
    if th > peak {
        peak = th;
        peak_time = t;
    }
}

fn level_value(level: real, rising: bool, th: real) -> real {
    if rising {
        return level - th;
    }
    return th - level;
}

fn substep(t0: real) {
    if overturned != 0u {
        return;
    }
    let h = hsub;
    var tau: real = 0.0;
    var events = 0u;
    for (var pieces = 0u; pieces < MAX_PIECES; pieces++) {
        if events >= P.max_events {
            break;
        }
        if mode == REST {
            if event_value(0u, REST, 0.0, false, y, tau, 0.0) < 0.0 {
                uplift(ground(tau));
            } else if event_value(0u, REST, 0.0, false, y, tau, h - tau) < 0.0 {
                tau += illinois(0u, REST, 0.0, false, y, tau, 0.0, h - tau);
                uplift(ground(tau));
            } else {
                return;
            }
        }
        if h - tau <= 0.0 {
            return;
        }
        let md = mode;
        let y0 = y;
        let pc = piece(md, y0, tau, h - tau);
        let hh = pc.hh;
        let y1 = pc.v;
        var levels = array<real, 2>(band, overturn);
        var risings = array<bool, 2>(false, true);
        if md == NEAR {
            levels = array<real, 2>(2.0 * band, 0.0);
            risings = array<bool, 2>(true, false);
        }
        var first_k = 2u;
        var first_s: real = 0.0;
        for (var k = 0u; k < 2u; k++) {
            let level = levels[k];
            let rising = risings[k];
            if level_value(level, rising, y1.x) > 0.0 {
                continue;
            }
            var lo: real = 0.0;
            if level_value(level, rising, y0.x) <= 0.0 {
                if !(md == NEAR && k == 1u && y0.y > 0.0 && y1.y < 0.0) {
                    continue;
                }
                lo = hh * (y0.y / (y0.y - y1.y));
                if rk4(md, y0, tau, lo).x <= 0.0 {
                    y = S(0.0, 0.0, y0.z, 0.0);
                    mode = REST;
                    return;
                }
            }
            let s = illinois(1u, md, level, rising, y0, tau, lo, hh);
            if first_k == 2u || s < first_s {
                first_k = k;
                first_s = s;
            }
        }
        var s = hh;
        var end = y1;
        if first_k != 2u {
            s = first_s;
            end = rk4(md, y0, tau, s);
        }
        if y0.y > 0.0 && end.y < 0.0 {
            let sm = s * (y0.y / (y0.y - end.y));
            let ym = rk4(md, y0, tau, sm);
            peak_at(ym.x, t0 + tau + sm);
        }
        peak_at(end.x, t0 + tau + s);
        y = end;
        tau += s;
        if first_k == 2u {
            if tau >= h {
                return;
            }
            continue;
        }
        events += 1u;
        let ag = ground(tau);
        if md == NEAR && first_k == 0u {
            y.w = band_rate(end.y, end.z, ag);
            mode = ROCK;
        } else if md == ROCK && first_k == 0u {
            mode = NEAR;
        } else if md == ROCK {
            overturned = 1u;
            overturn_time = t0 + tau;
            return;
        } else {
            impacts += 1u;
            let w2 = -ratio * end.y;
            let phi = end.z + PI;
            if abs(w2) < rest_velocity {
                y = S(0.0, 0.0, phi, 0.0);
                mode = REST;
            } else {
                y = S(0.0, w2, phi, 0.0);
            }
        }
    }
    y = S(0.0, 0.0, y.z, 0.0);
    mode = REST;
}

fn bounds(motion: u32, k: u32, scale: real) -> vec2<real> {
    var a = vec2<real>(0.0, 0.0);
    if motion != NO_MOTION {
        let offset = motion_index[2u * motion];
        let len = motion_index[2u * motion + 1u];
        if k + 1u < len {
            a = vec2<real>(accel[offset + k], accel[offset + k + 1u]);
        }
    }
    return vec2<real>(scale * a.x, scale * a.y);
}

@compute @workgroup_size(64)
fn podium(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * P.row;
    if i >= P.n {
        return;
    }
    let dt = globals[0];
    hsub = globals[1];
    rest_velocity = globals[2];
    let at = 16u * i;
    gm = sys_real[at];
    pg = sys_real[at + 1u];
    alpha = sys_real[at + 2u];
    sa = sys_real[at + 3u];
    ca = sys_real[at + 4u];
    p_hat_sq = sys_real[at + 5u];
    size = sys_real[at + 6u];
    band = sys_real[at + 7u];
    omega_floor = sys_real[at + 8u];
    ratio = sys_real[at + 9u];
    threshold = sys_real[at + 10u];
    overturn = sys_real[at + 11u];
    let scale = sys_real[at + 12u];
    let mx = sys_u32[2u * i];
    let my = sys_u32[2u * i + 1u];
    let st = 8u * i;
    y = S(state[st], state[st + 1u], state[st + 2u], state[st + 3u]);
    peak = state[st + 4u];
    peak_time = state[st + 5u];
    overturn_time = state[st + 6u];
    mode = counts[3u * i];
    impacts = counts[3u * i + 1u];
    overturned = counts[3u * i + 2u];

    let n = real(P.substeps);
    for (var k = P.k0; k < P.k1; k++) {
        if overturned != 0u {
            break;
        }
        let xb = bounds(mx, k, scale);
        let yb = bounds(my, k, scale);
        for (var j = 0u; j < P.substeps; j++) {
            let fl = real(j) / n;
            let fr = real(j + 1u) / n;
            gl = vec2<real>(xb.x + (xb.y - xb.x) * fl, yb.x + (yb.y - yb.x) * fl);
            gr = vec2<real>(xb.x + (xb.y - xb.x) * fr, yb.x + (yb.y - yb.x) * fr);
            substep(real(k) * dt + real(j) * hsub);
        }
    }

    state[st] = y.x;
    state[st + 1u] = y.y;
    state[st + 2u] = y.z;
    state[st + 3u] = y.w;
    state[st + 4u] = peak;
    state[st + 5u] = peak_time;
    state[st + 6u] = overturn_time;
    counts[3u * i] = mode;
    counts[3u * i + 1u] = impacts;
    counts[3u * i + 2u] = overturned;
}
