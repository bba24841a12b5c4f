/* cielo: the thesis sky, "Shader 1" (Annex 3 of Miranda 2001), the optical depth in closed
   form. As printed (model "thesis", the default):
    - the ray starts at P - I and runs along I, both in shader space; z is the altitude;
    - tau is the printed formula (no decremento in the exponents, a jump at |zd| = 1e-9) over
      a fixed length of 3, not the distance to P;
    - the light is what reaches the shader-space origin (the listing passes an unset point,
      zero in BMRT), not the sample;
    - Ov = exp(-tau (21, 2.25, 1)) is used as the opacity although it is a transmittance, and
      Cv = li Ov; with red attenuated most the sky comes out blue.
   The other models keep all of that but the optical depth, which skyopticaldepth (the listing's
   formula for "thesis") integrates correctly over a segment of length te: "exact", "quadrature" (relative error tolerance),
   "gauss" (gausspoints nodes), "radial" (a planet of radius planetradius below the origin).
   k is the listing's and unused. A negative densidad is refused (no atmosphere), and an unknown
   model warned of. */
volume cielo(float densidad = 60, decremento = 400; float k = 50; float iluminacion = 1; color colorilum = 1;
             string model = "thesis"; float te = 3, tolerance = 1e-4, gausspoints = 16, planetradius = 100)
{
  if (model != "thesis" && model != "exact" && model != "quadrature" && model != "gauss" && model != "radial")
    warning("unknown model \"%s\" (thesis, exact, quadrature, gauss, radial); the thesis listing is used", model);
  if (densidad < 0) {
    error("parameter \"densidad\" is negative (%f); a density must be >= 0; the atmosphere is not applied", densidad);
  } else {
    point origen = transform("shader", P - I);
    vector IN = normalize(vtransform("shader", I));
    /* As printed (model "thesis"), with te = 3:
         tau = abs(zd) > 1e-9 ? abs((densidad te) (exp(-(z0 + zd te)) - exp(-z0)) / (decremento / zd))
                              : abs(densidad te exp(-(decremento z0)));
       skyopticaldepth computes the same bits for "thesis", in one call. */
    float tau = skyopticaldepth(model, densidad, decremento, origen, IN, te, tolerance, gausspoints, planetradius);
    color li = 0;
    if (iluminacion > 0) {
      point PW = transform("shader", "current", point(0, 0, 0));
      illuminance(PW) { li += Cl; }
    } else {
      li = colorilum;
    }
    color Ov = color(exp(-tau * 21), exp(-tau * 2.25), exp(-tau));
    color Cv = li * Ov;
    Ci = Cv + (1 - Ov) * Ci;
    Oi = Ov + (1 - Ov) * Oi;
  }
}
