/* glass: BMRT's ray-traced glass. A dielectric that reflects and refracts by the Fresnel
 * equations, traced both ways, with a plastic-like highlight; the refracted ray runs through
 * the surface's Interior volume going in and its Exterior coming out. */
surface glass(float Ka = 0.2, Kd = 0, Ks = 0.5, Kr = 1, Kt = 1, roughness = 0.05, eta = 1.5;
              color transmitcolor = 1)
{
    vector In = normalize(I);
    normal Nn = normalize(N);
    float entering = In . Nn < 0 ? 1 : 0;
    normal Nf = entering != 0 ? Nn : -Nn;
    /* refract()'s eta: the index of the side I comes from over that of the side it enters */
    float kr, kt;
    vector R, T;
    fresnel(In, Nf, entering != 0 ? 1 / eta : eta, kr, kt, R, T);
    color c = Cs * (Ka * ambient() + Kd * diffuse(Nf)) + Ks * specular(Nf, -In, roughness);
    if (Kr * kr > 0)
        c += Kr * kr * trace(P, R);
    if (Kt * kt > 0)
        c += Kt * kt * transmitcolor * trace(P, T);
    Oi = 1;
    Ci = c;
}
