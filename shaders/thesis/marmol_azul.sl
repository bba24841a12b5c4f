/* marmol_azul: the thesis blue marble (thesis Fig. 3.4), four octaves of signed noise in
   shader space through a spline of blues, lit as plastic. As printed, Oi is left as it is. */
#define snoise(x) (2 * noise(x) - 1)

#define AZUL_PALIDO color(0.25, 0.25, 0.35)
#define AZUL_MEDIO color(0.10, 0.10, 0.30)
#define AZUL_FUERTE color(0.05, 0.05, 0.26)
#define AZUL_OBSCURO color(0.03, 0.03, 0.20)
#define NNOISE 4

color color_marmol(float m)
{
  return color spline(clamp(2 * m + 0.75, 0, 1), AZUL_PALIDO, AZUL_PALIDO, AZUL_MEDIO, AZUL_MEDIO, AZUL_MEDIO,
                      AZUL_PALIDO, AZUL_PALIDO, AZUL_FUERTE, AZUL_FUERTE, AZUL_OBSCURO, AZUL_OBSCURO, AZUL_PALIDO,
                      AZUL_OBSCURO);
}

surface marmol_azul(uniform float Ka = 1; uniform float Kd = 0.8; uniform float Ks = 0.2;
                    uniform float esctextura = 2.5; uniform float rugosidad = 0.1)
{
  point NN = normalize(faceforward(N, I));
  point PP = transform("shader", P) * esctextura;
  float marmol = 0, f = 1, i;
  for (i = 0; i < NNOISE; i += 1) {
    marmol += snoise(PP * f) / f;
    f *= 2.17;
  }
  color Ct = color_marmol(marmol);
  Ci = Os * (Ct * (Ka * ambient() + Kd * diffuse(NN)) + Ks * specular(NN, normalize(-I), rugosidad));
}
