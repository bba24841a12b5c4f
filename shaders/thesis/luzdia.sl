/* luzdia: the thesis sun (Annex 3 of Miranda 2001), light travelling along "sol".
   As printed, sol is a point: it goes through the light's whole transform (a translation at
   the LightSource shifts the direction), and its default is a sun overhead shining down. The
   cone of PI reads as BMRT read it: light along the axis alone (docs/shading-language.md). */
light luzdia(float intensity = 1; color lightcolor = 1; point sol = (0, 0, -1))
{
  point D = transform("world", sol);
  solar(D, PI)
    Cl = intensity * lightcolor;
}
