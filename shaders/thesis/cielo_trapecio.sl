/* cielo_trapecio: the thesis sky, "Shader 2" (Annex 3 of Miranda 2001; named cielo there),
   the optical depth by an adaptive trapezoid march from P - I along I in shader space, the
   light collected at every sample. As printed:
    - the step is 1 / (k dtau + 0.001) clamped to [incrementomin, incrementomax], the first
      one jittered by random(), the march ends at min(length(I), finintegral) - 0.0001;
    - the emission is density times opacity, hence the factor 15 in the composite;
    - the channel factors are (1, 2.25, 21), against (21, 2.25, 1) in cielo;
    - debug > 0 prints the step count.
   A negative densidad is refused (no atmosphere). The march ends where no later sample can
   change a bit of its result (the empty air above, on a ray going up). */
#define DENSIDAD_ATMOSFERICA(PP, densidad, decremento, iluminacion, g, li, colorilum) \
  li = 0; \
  g = densidad * exp(-decremento * zcomp(PP)); \
  if (iluminacion > 0) { \
    point PW = transform("shader", "current", PP); \
    illuminance(PW) { li += Cl; } \
  } else { \
    li = colorilum; \
  }

volume cielo_trapecio(float densidad = 60, decremento = 400; float iniciointegral = 0, finintegral = 100;
                      float incrementomin = 0.01, incrementomax = 2.5; float k = 50; float debug = 0;
                      float iluminacion = 1; color colorilum = 1)
{
  point origen = transform("shader", P - I);
  vector incidente = vtransform("shader", I);
  vector IN = normalize(incidente);
  color Cv = 0, Ov = 0;  /* the volume's colour and opacity */
  float te = min(length(incidente), finintegral) - 0.0001;
  float t = iniciointegral, nincrementos = 0;
  float ss, dtau, ult_dtau, tau;
  color li, ult_li, luztau, dC, dO;
  point PP;
  if (densidad < 0)
    error("parameter \"densidad\" is negative (%f); a density must be >= 0; the atmosphere is not applied", densidad);
  else if (t < te) {
    PP = origen + t * IN;
    DENSIDAD_ATMOSFERICA(PP, densidad, decremento, iluminacion, dtau, li, colorilum);
    ss = random() * min(clamp(1 / (k * dtau + .001), incrementomin, incrementomax), te - t);
    t += ss;
    nincrementos += 1;
    /* On a ray going up through air thinning with altitude, once the density is 0 every
       later one is 0 too, so every later segment adds exactly 0 to Cv and Ov: the march stops
       there with the listing's result (densities are never negative, so -1 stops nothing).
       debug > 0 marches to the end, to print the listing's step count. */
    float vacio = zcomp(IN) >= 0 && decremento >= 0 && debug <= 0 ? 0 : -1;
    while (t <= te && dtau != vacio) {
      ult_dtau = dtau;
      ult_li = li;
      PP = origen + t * IN;
      DENSIDAD_ATMOSFERICA(PP, densidad, decremento, iluminacion, dtau, li, colorilum);
      /* this segment's colour and opacity, accumulated front to back */
      tau = .5 * ss * (dtau + ult_dtau);
      luztau = .5 * ss * (li * dtau + ult_li * ult_dtau);
      dO = 1 - color(exp(-tau), exp(-tau * 2.25), exp(-tau * 21));
      dC = luztau * dO;
      Cv += (1 - Ov) * dC;
      Ov += (1 - Ov) * dO;
      ss = max(min(clamp(1 / (k * dtau + .001), incrementomin, incrementomax), te - t), 0.0005);
      t += ss;
      nincrementos += 1;
    }
    Ci = 15 * Cv + (1 - Ov) * Ci;
    Oi = Ov + (1 - Ov) * Oi;
    if (debug > 0)
      printf("cielo_trapecio: %f steps from %f to %f\n", nincrementos, iniciointegral, te);
  }
}
