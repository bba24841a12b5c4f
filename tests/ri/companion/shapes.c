/*
 * shapes.c: a scene in the style of the RenderMan Companion examples, plain C99 against
 * <ri.h>. Writes its RIB to standard output.
 */
#include <ri.h>

#define NU 4
#define NV 4

static RtPoint Square[4] = {{0.5, 0.5, 0.5}, {0.5, -0.5, 0.5}, {-0.5, -0.5, 0.5}, {-0.5, 0.5, 0.5}};

static void go(void);
static void patch(void);

int main(void)
{
    RtFloat fov = 45.0;
    RtPoint from = {0, 0, -10}, to = {0, 0, 0};
    RtFloat intensity = 0.8;

    RiBegin(RI_NULL);
        RiDisplay("shapes.tif", RI_FILE, RI_RGBA, RI_NULL);
        RiFormat(320, 240, 1.0);
        RiProjection(RI_PERSPECTIVE, RI_FOV, &fov, RI_NULL);
        RiTranslate(0.0, 0.0, 5.0);
        RiWorldBegin();
            RiLightSource(RI_AMBIENTLIGHT, RI_INTENSITY, &intensity, RI_NULL);
            RiLightSource(RI_DISTANTLIGHT, RI_FROM, from, RI_TO, to, RI_NULL);
            RiSurface(RI_PLASTIC, RI_NULL);
            go();
        RiWorldEnd();
    RiEnd();
    return 0;
}

static void go(void)
{
    RtColor red = {1.0, 0.0, 0.0}, blue = {0.0, 0.0, 1.0};
    RtFloat roughness = 0.2;

    RiAttributeBegin();
        RiColor(red);
        RiTranslate(-1.5, 0.0, 0.0);
        RiSphere(1.0, -1.0, 1.0, 360.0, RI_NULL);
    RiAttributeEnd();
    RiAttributeBegin();
        RiColor(blue);
        RiSurface(RI_METAL, RI_ROUGHNESS, &roughness, RI_NULL);
        RiPolygon(4, RI_P, (RtPointer)Square, RI_NULL);
    RiAttributeEnd();
    patch();
}

static void patch(void)
{
    RtPoint mesh[NU * NV];
    int u, v;

    for (v = 0; v < NV; v++)
        for (u = 0; u < NU; u++) {
            mesh[v * NU + u][0] = (RtFloat)u / (NU - 1) - 0.5f;
            mesh[v * NU + u][1] = (RtFloat)v / (NV - 1) - 0.5f;
            mesh[v * NU + u][2] = ((u + v) % 2) ? 0.25f : 0.0f;
        }
    RiAttributeBegin();
        RiTranslate(1.5, 0.0, 0.0);
        RiBasis(RiBezierBasis, RI_BEZIERSTEP, RiBezierBasis, RI_BEZIERSTEP);
        RiPatchMesh(RI_BICUBIC, NU, RI_NONPERIODIC, NV, RI_NONPERIODIC, RI_P, (RtPointer)mesh, RI_NULL);
    RiAttributeEnd();
}
