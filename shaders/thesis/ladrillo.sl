/* ladrillo: the thesis brick wall (thesis Fig. 2.3), a regular pattern over s and t: bricks
   of 0.25 x 0.08 in rows offset by half a brick, mortar 0.01 wide, lit as matte. */
#define ANCHOLADRILLO 0.25
#define ALTOLADRILLO 0.08
#define ANCHOMEZCLA 0.01

#define ANCHOLM (ANCHOLADRILLO + ANCHOMEZCLA)
#define ALTOLM (ALTOLADRILLO + ANCHOMEZCLA)
#define FANM (ANCHOMEZCLA * 0.5 / ANCHOLM)
#define FALM (ANCHOMEZCLA * 0.5 / ALTOLM)

surface ladrillo(uniform float Ka = 1; uniform float Kd = 1;
                 uniform color Cladrillo = color(0.5, 0.15, 0.14);
                 uniform color Cmezcla = color(0.5, 0.5, 0.5))
{
  point Nf = normalize(faceforward(N, I));
  float ss = s / ANCHOLM, tt = t / ALTOLM;
  if (mod(tt * 0.5, 1) > 0.5)
    ss += 0.5;  /* every other row */
  ss -= floor(ss);
  tt -= floor(tt);
  float w = step(FANM, ss) - step(1 - FANM, ss);
  float h = step(FALM, tt) - step(1 - FALM, tt);
  color Ct = mix(Cmezcla, Cladrillo, w * h);
  Oi = Os;
  Ci = Os * Ct * (Ka * ambient() + Kd * diffuse(Nf));
}
