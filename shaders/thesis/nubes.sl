/* nubes: the thesis clouds (Annex 3 of Miranda 2001). A sphere's back face marches a solid fBm
 * density toward the eye, and at every sample a second march toward each light gives the
 * cloud's own shadow; the front face lets the ray through.
 *
 * As in the listing (model "thesis", the default):
 *  - density 0.5 + 0.5 fBm(P freqnoise + movimiento) (7 octaves, lacunarity 2, gain 0.65,
 *    octaves faded by the march's step times freqnoise), raised to the power 7.28; the shadow
 *    march fades by its own step, incrementosombra, so with the defaults (0.5 * 2 = 1, past
 *    the fade's end) it sees no octave: a uniform density;
 *  - the march starts at P (the back face, in object space), jittered by random() *
 *    incremento, and runs 20 object-space units toward the eye whatever the sphere's size;
 *  - the main march's trapezoid keeps the first sample as its "previous" sample for every
 *    segment (the listing never updates ult_dtau and ult_li there; the shadow march does);
 *  - Ka and Kd are declared but unused.
 * Changes: the loops as printed never end (once d reaches the end, the step, clamped to at
 * most fin - d, is 0): a step that no longer advances ends them. The march toward a light
 * runs its whole length, as toward the thesis's sun at infinity (the listing stops at
 * length(L), which a solar light does not give). A uniform shadow density makes every shadow
 * march of a point the same: it is marched once and its value reused, the same bits.
 * Model "chord" marches only the chord of the sphere (object space, centred at its origin) in
 * both marches, with a proper trapezoid: the same look where the noise is inside the sphere,
 * for a fraction of the samples. */

#define MARCHLENGTH 20
#define LEASTSTEP 0.005

/* The density at q (object space), its octaves faded by a march's step. */
float nubesdensity(point q; point movimiento; float freqnoise, step)
{
    float amp = 1, fw = step * freqnoise, sum = 0;
    point pp = q * freqnoise;
    uniform float octave;
    for (octave = 0; octave < 7; octave += 1) {
        float fade = 1 - smoothstep(0.2, 0.75, fw);
        if (fade <= 0)
            break; /* every later octave is finer still */
        sum += amp * fade * (2 * float noise(pp + movimiento) - 1);
        amp *= 0.65;
        pp *= 2;
        fw *= 2;
    }
    return pow(clamp(0.5 + 0.5 * sum, 0, 1), 7.28);
}

/* Where a ray from q (inside a sphere of the radius about the origin) along unit w leaves it. */
float exitdistance(point q; vector w; float radius)
{
    float b = vector q . w, c = vector q . vector q - radius * radius;
    float disc = b * b - c;
    return disc > 0 ? max(0, -b + sqrt(disc)) : 0;
}

/* The opacity between q and a light along w (object space). */
float shadowopacity(point q; vector w; float radius, chord, flat, flatdensity;
                    float densidadsombra, incrementosombra, freqnoise; point movimiento;
                    output float memofinal, memoopacity)
{
    float final = chord != 0 ? exitdistance(q, w, radius) : MARCHLENGTH;
    float opacity = 0;
    if (flat != 0 && final == memofinal) {
        opacity = memoopacity;
    } else {
        float d = 0, ss = min(incrementosombra, final);
        float last = flat != 0 ? flatdensity : nubesdensity(q, movimiento, freqnoise, incrementosombra);
        while (d <= final) {
            ss = clamp(ss, LEASTSTEP, final - d);
            if (!(ss > 0))
                break;
            d += ss;
            float dtau = flat != 0 ? flatdensity : nubesdensity(q + d * w, movimiento, freqnoise, incrementosombra);
            float tau = densidadsombra * ss / 2 * (dtau + last);
            opacity += (1 - opacity) * (1 - exp(-tau));
            last = dtau;
        }
        if (flat != 0) {
            memofinal = final;
            memoopacity = opacity;
        }
    }
    return opacity;
}

/* The light scattered at object point q: each light's, shadowed by the cloud between. */
color lightat(point q; float radius, chord, flat, flatdensity;
              float densidadsombra, incrementosombra, freqnoise; point movimiento;
              output float memofinal, memoopacity)
{
    color sum = 0;
    illuminance(transform("object", "current", q)) {
        color c = Cl;
        if (densidadsombra > 0)
            c *= 1 - shadowopacity(q, normalize(vtransform("object", L)), radius, chord, flat, flatdensity,
                                   densidadsombra, incrementosombra, freqnoise, movimiento, memofinal, memoopacity);
        sum += c;
    }
    return sum;
}

surface nubes(float Ka = 0.127, Kd = 1;
              float densidadopacidad = 1, densidadluz = 1, densidadsombra = 1;
              float incremento = 0.1, incrementosombra = 0.5;
              float freqnoise = 2.0;
              point movimiento = 0.1;
              string model = "thesis")
{
    if (model != "thesis" && model != "chord")
        warning("unknown model \"%s\" (thesis, chord); the thesis listing is used", model);
    Ci = 0;
    Oi = 0;
    if (N . I > 0) {
        uniform float chord = model == "chord" ? 1 : 0;
        point Pobj = transform("object", P);
        vector Iobj = normalize(vtransform("object", -I));
        float radius = length(vector Pobj);
        float fin = chord != 0 ? exitdistance(Pobj, Iobj, radius) : MARCHLENGTH;
        uniform float flat = 1 - smoothstep(0.2, 0.75, incrementosombra * freqnoise) <= 0 ? 1 : 0;
        float flatdensity = flat != 0 ? nubesdensity(Pobj, movimiento, freqnoise, incrementosombra) : 0;
        float memofinal = -1, memoopacity = 0;

        float d = random() * incremento;
        float ss = min(incremento, fin - d);
        point q = Pobj + d * Iobj;
        float lasttau = nubesdensity(q, movimiento, freqnoise, incremento);
        color lastlight = lightat(q, radius, chord, flat, flatdensity, densidadsombra, incrementosombra, freqnoise,
                                  movimiento, memofinal, memoopacity);
        while (d <= fin) {
            ss = clamp(ss, LEASTSTEP, fin - d);
            if (!(ss > 0))
                break;
            d += ss;
            q = Pobj + d * Iobj;
            float dtau = nubesdensity(q, movimiento, freqnoise, incremento);
            color li = lightat(q, radius, chord, flat, flatdensity, densidadsombra, incrementosombra, freqnoise,
                               movimiento, memofinal, memoopacity);
            float tau = densidadopacidad * ss / 2 * (dtau + lasttau);
            color luztau = densidadluz * ss / 2 * (li * dtau + lastlight * lasttau);
            Ci += (1 - Oi) * luztau;
            Oi += (1 - Oi) * (1 - exp(-tau));
            if (chord != 0) {
                lasttau = dtau;
                lastlight = li;
            }
        }
    }
}
