// The fixed-step scheme of seisfe_gpu::ColumnEnsemble (the deformable rocking
// column-foundation of Section 4.2.2 with the full-contact impact), one invocation per
// system. It mirrors src/column/scheme.rs and the rocking crate's flexible::physics and
// flexible::impact statement by statement (same operations, same order), so that in f64
// the two backends differ only by the rounding of sin and cos. Prepended by the host:
// `alias real = f64;` (or f32), the trig functions rsin, rcos, bindings.wgsl and steps.wgsl.

// Buffers (bound in bindings.wgsl):
// globals: dt, h, rest_velocity
// sys_real: 12 per system: m, m_b, I_bc, H, b, wn, xi, g, overturn, scale, mechanism, 0
// sys_u32: 1 per system: motion
// motion_index: 2 per motion: offset, length (into accel)
// state: 10 per system: theta, theta', u, u', side, peak theta, its time, peak u, its
// time, overturn time
// counts: 2 per system: impacts, overturned

alias S = vec4<real>; // theta, theta', u, u'

// The column (FlexibleColumn).
var<private> cm: real;
var<private> cmb: real;
var<private> cibc: real;
var<private> ch: real;
var<private> cb: real;
var<private> cwn: real;
var<private> cxi: real;
var<private> cg: real;
var<private> overturn: real;
var<private> mechanism: u32; // 0 FullContact, 1 CheckUplift
var<private> rest_velocity: real;

// The current piece: mode (pivot side, 0 in full contact), linear ground acceleration.
var<private> side: real;
var<private> a_l: real;
var<private> a_r: real;
var<private> hsub: real;

// The system's state.
var<private> y: S;
var<private> peak_th: real;
var<private> peak_th_t: real;
var<private> peak_u: real;
var<private> peak_u_t: real;
var<private> overturn_time: real;
var<private> impacts: u32;
var<private> overturned: u32;

fn ag(tau: real) -> real {
    return a_l + (a_r - a_l) * (tau / hsub);
}

// Eq. 4.15-4.16 as seisfe_rocking::flexible::physics::rocking_accel.
fn rocking_accel(s: real, v: S, a: real) -> vec2<real> {
    let th = v.x;
    let w = v.y;
    let u = v.z;
    let ud = v.w;
    let sn = rsin(th);
    let cs = rcos(th);
    let sbu = s * cb - u;
    let m11 = cibc + cm * (ch * ch + cb * cb - 2.0 * s * cb * u + u * u);
    let r1 = -cmb * a * s * cb * sn - cm * a * (ch * cs + s * cb * sn - u * sn)
        + 2.0 * cm * w * ud * sbu
        - cmb * cg * s * cb * cs
        + cm * cg * (ch * sn - s * cb * cs + u * cs);
    let r2 = -a * cs - 2.0 * cxi * cwn * ud - w * w * sbu + cg * sn - cwn * cwn * u;
    let det = m11 - cm * ch * ch;
    let th_dd = (r1 - cm * ch * r2) / det;
    return vec2<real>(th_dd, r2 - ch * th_dd);
}

// Eq. 4.17 as flexible::physics::contact_accel.
fn contact_accel(u: real, ud: real, a: real) -> real {
    return -a - 2.0 * cxi * cwn * ud - cwn * cwn * u;
}

// Eq. 4.19 as flexible::physics::uplift_margin.
fn uplift_margin(s: real, u: real, ud: real) -> real {
    return s * (2.0 * cxi * cwn * ud + cwn * cwn * u) * ch - cg * ((cm + cmb) / cm * cb - s * u);
}

// Eq. 4.23 as flexible::physics::rocking_kinetic_energy.
fn rocking_kinetic_energy(s: real, w: real, u: real, ud: real) -> real {
    return 0.5 * cibc * w * w
        + 0.5 * cm * ((cb * cb + ch * ch + u * u - 2.0 * s * cb * u) * w * w + ud * ud + 2.0 * ch * w * ud);
}

fn angular_momentum_numerator(u: real) -> real {
    return cibc - 2.0 * cmb * cb * cb + cm * (ch * ch + u * u - cb * cb);
}

// What follows an impact: pivot side (0 in full contact), theta', u'.
struct Impact {
    side: real,
    w: real,
    ud: real,
}

// flexible::impact: full contact (Eq. 4.22; Eq. 4.25 where Eq. 4.22 would create kinetic
// energy), or with mechanism 1 (CheckUplift) rocking on the new pivot where Eq. 4.19
// holds there (Eq. 4.26; Eq. 4.27 where that would create energy).
fn impact(mech: u32, s1: real, w1: real, u: real, v1: real) -> Impact {
    let e1 = rocking_kinetic_energy(s1, w1, u, v1);
    let s2 = -s1;
    if mech == 1u && uplift_margin(s2, u, v1) > 0.0 {
        let den = cibc + cm * (ch * ch + u * u + cb * cb - 2.0 * s2 * cb * u);
        let w2 = angular_momentum_numerator(u) / den * w1;
        let e2 = rocking_kinetic_energy(s2, w2, u, v1);
        if e2 <= e1 {
            return Impact(s2, w2, v1);
        }
        return Impact(0.0, 0.0, ch * w1 + v1);
    }
    let v2 = angular_momentum_numerator(u) / (cm * ch) * w1 + v1;
    let e2 = 0.5 * cm * v2 * v2;
    if e2 > e1 {
        return Impact(0.0, 0.0, ch * w1 + v1);
    }
    return Impact(0.0, 0.0, v2);
}

fn f(v: S, a: real) -> S {
    if side == 0.0 {
        return S(0.0, 0.0, v.w, contact_accel(v.z, v.w, a));
    }
    let acc = rocking_accel(side, v, a);
    return S(v.y, acc.x, v.w, acc.y);
}

fn rk4(v: S, tau: real, hh: real) -> S {
    let half = 0.5 * hh;
    let a_mid = ag(tau + half);
    let k1 = f(v, ag(tau));
    let k2 = f(v + half * k1, a_mid);
    let k3 = f(v + half * k2, a_mid);
    let k4 = f(v + hh * k3, ag(tau + hh));
    let h6 = hh / 6.0;
    return v + h6 * (k1 + 2.0 * k2 + 2.0 * k3 + k4);
}

// The event functions of column/scheme.rs, positive before their crossing:
// 0: -uplift margin of side sgn, 1: overturn - sgn theta, 2: sgn theta.
fn event_value(kind: u32, sgn: real, y0: S, tau: real, x: real) -> real {
    let v = rk4(y0, tau, x);
    if kind == 0u {
        return -uplift_margin(sgn, v.z, v.w);
    }
    if kind == 1u {
        return overturn - sgn * v.x;
    }
    return sgn * v.x;
}

// root.rs's illinois on event_value.
fn illinois(kind: u32, sgn: real, y0: S, tau: real, lo: real, hi: real) -> real {
    var a = lo;
    var b = hi;
    var fa = event_value(kind, sgn, y0, tau, a);
    var fb = event_value(kind, sgn, y0, tau, b);
    var which = 0;
    for (var it = 0u; it < P.iterations; it++) {
        if fa == fb {
            break;
        }
        let c = (a * fb - b * fa) / (fb - fa);
        let fc = event_value(kind, sgn, y0, tau, c);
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

fn enter_contact() {
    let up = uplift_margin(1.0, y.z, y.w);
    let down = uplift_margin(-1.0, y.z, y.w);
    if up > 0.0 && up >= down {
        side = 1.0;
    } else if down > 0.0 {
        side = -1.0;
    } else {
        side = 0.0;
    }
}

fn peak_theta_at(th: real, t: real) {
    if abs(th) > peak_th {
        peak_th = abs(th);
        peak_th_t = t;
    }
}

fn peak_drift_at(u: real, t: real) {
    if abs(u) > peak_u {
        peak_u = abs(u);
        peak_u_t = t;
    }
}

fn extrema(t0: real, tau_a: real, ya: S, tau_b: real, yb: S) {
    if ya.y * yb.y < 0.0 {
        let s = (tau_b - tau_a) * (ya.y / (ya.y - yb.y));
        let ym = rk4(ya, tau_a, s);
        peak_theta_at(ym.x, t0 + (tau_a + s));
    }
    peak_theta_at(yb.x, t0 + tau_b);
    if ya.w * yb.w < 0.0 {
        let s = (tau_b - tau_a) * (ya.w / (ya.w - yb.w));
        let ym = rk4(ya, tau_a, s);
        peak_drift_at(ym.z, t0 + (tau_a + s));
    }
    peak_drift_at(yb.z, t0 + tau_b);
}

fn substep(t0: real) {
    let h = hsub;
    var tau: real = 0.0;
    var events = 0u;
    loop {
        let hh = h - tau;
        if hh <= 0.0 {
            return;
        }
        let y0 = y;
        let y1 = rk4(y0, tau, hh);
        if side == 0.0 {
            var up: real = 0.0;
            if events < P.max_events {
                if uplift_margin(1.0, y1.z, y1.w) > 0.0 {
                    up = 1.0;
                } else if uplift_margin(-1.0, y1.z, y1.w) > 0.0 {
                    up = -1.0;
                }
            }
            if up == 0.0 {
                extrema(t0, tau, y0, h, y1);
                y = y1;
                return;
            }
            let s = illinois(0u, up, y0, tau, 0.0, hh);
            let yc = rk4(y0, tau, s);
            extrema(t0, tau, y0, tau + s, yc);
            tau += s;
            events += 1u;
            y = S(0.0, 0.0, yc.z, yc.w);
            side = up;
            continue;
        }
        let sd = side;
        if sd * y1.x >= overturn {
            let s = illinois(1u, sd, y0, tau, 0.0, hh);
            let yc = rk4(y0, tau, s);
            extrema(t0, tau, y0, tau + s, yc);
            overturned = 1u;
            overturn_time = t0 + (tau + s);
            y = yc;
            return;
        }
        var cross = sd * y1.x < 0.0;
        var hb = hh;
        if !cross && y0.y * y1.y < 0.0 && sd * y0.y < 0.0 {
            let s = hh * (y0.y / (y0.y - y1.y));
            let ym = rk4(y0, tau, s);
            if sd * ym.x < 0.0 {
                cross = true;
                hb = s;
            }
        }
        if !cross {
            extrema(t0, tau, y0, h, y1);
            y = y1;
            return;
        }
        var lo: real = 0.0;
        var found = sd * y0.x > 0.0;
        var probe = hb;
        for (var p = 0; p < 3; p++) {
            if found {
                break;
            }
            probe *= 0.5;
            if sd * rk4(y0, tau, probe).x > 0.0 {
                lo = probe;
                found = true;
            }
        }
        events += 1u;
        if !found {
            y = S(0.0, 0.0, y0.z, y0.w);
            side = 0.0;
            continue;
        }
        let s = illinois(2u, sd, y0, tau, lo, hb);
        let yc = rk4(y0, tau, s);
        extrema(t0, tau, y0, tau + s, yc);
        tau += s;
        impacts += 1u;
        var out = impact(mechanism, sd, yc.y, yc.z, yc.w);
        if out.side != 0.0 && (events >= P.max_events || abs(out.w) < rest_velocity) {
            out = impact(0u, sd, yc.y, yc.z, yc.w);
        }
        y = S(0.0, out.w, yc.z, out.ud);
        side = out.side;
        if side == 0.0 && events < P.max_events {
            enter_contact();
        }
    }
}

@compute @workgroup_size(64)
fn column(@builtin(global_invocation_id) gid: vec3<u32>) {
    let i = gid.x + gid.y * P.row;
    if i >= P.n {
        return;
    }
    let dt = globals[0];
    hsub = globals[1];
    rest_velocity = globals[2];
    let sys = 12u * i;
    cm = sys_real[sys];
    cmb = sys_real[sys + 1u];
    cibc = sys_real[sys + 2u];
    ch = sys_real[sys + 3u];
    cb = sys_real[sys + 4u];
    cwn = sys_real[sys + 5u];
    cxi = sys_real[sys + 6u];
    cg = sys_real[sys + 7u];
    overturn = sys_real[sys + 8u];
    let scale = sys_real[sys + 9u];
    mechanism = u32(sys_real[sys + 10u]);
    let at = 10u * i;
    let motion = sys_u32[i];
    let offset = motion_index[2u * motion];
    let len = motion_index[2u * motion + 1u];

    y = S(state[at], state[at + 1u], state[at + 2u], state[at + 3u]);
    side = state[at + 4u];
    peak_th = state[at + 5u];
    peak_th_t = state[at + 6u];
    peak_u = state[at + 7u];
    peak_u_t = state[at + 8u];
    overturn_time = state[at + 9u];
    impacts = counts[2u * i];
    overturned = counts[2u * i + 1u];

    let n = real(P.substeps);
    for (var k = P.k0; k < P.k1; k++) {
        if overturned != 0u {
            break;
        }
        var a0: real = 0.0;
        var a1: real = 0.0;
        if k + 1u < len {
            a0 = accel[offset + k];
            a1 = accel[offset + k + 1u];
        }
        a0 = scale * a0;
        a1 = scale * a1;
        for (var j = 0u; j < P.substeps; j++) {
            let fl = real(j) / n;
            let fr = real(j + 1u) / n;
            let t0 = real(k) * dt + real(j) * hsub;
            a_l = a0 + (a1 - a0) * fl;
            a_r = a0 + (a1 - a0) * fr;
            substep(t0);
            if overturned != 0u {
                break;
            }
        }
    }

    state[at] = y.x;
    state[at + 1u] = y.y;
    state[at + 2u] = y.z;
    state[at + 3u] = y.w;
    state[at + 4u] = side;
    state[at + 5u] = peak_th;
    state[at + 6u] = peak_th_t;
    state[at + 7u] = peak_u;
    state[at + 8u] = peak_u_t;
    state[at + 9u] = overturn_time;
    counts[2u * i] = impacts;
    counts[2u * i + 1u] = overturned;
}
