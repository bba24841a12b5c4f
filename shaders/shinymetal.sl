/* shinymetal: metal plus a mirror reflection, from an environment map or, when texturename
 * is "raytrace" or "reflection" (BMRT's convention), traced. */
surface shinymetal(float Ka = 1, Ks = 1, Kr = 1, roughness = 0.1; string texturename = "")
{
  normal Nf = faceforward(N, I);
  vector V = -normalize(I);
  color c = Ka * ambient() + Ks * specular(Nf, V, roughness);
  if (Kr != 0) {
    vector R = reflect(normalize(I), Nf);
    if (texturename == "raytrace" || texturename == "reflection")
      c += Kr * trace(P, R);
    else if (texturename != "")
      c += Kr * color environment(texturename, R);
  }
  Oi = Os;
  Ci = Os * Cs * c;
}
