/* bumpy: P moves along N by Km times the texture's value at (s, t); N is the displaced
 * surface's normal. */
displacement bumpy(float Km = 1; string texturename = "")
{
  if (texturename != "") {
    float amp = Km * float texture(texturename, s, t);
    P += amp * normalize(N);
    N = calculatenormal(P);
  }
}
