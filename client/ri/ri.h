#ifndef RIBFARM_RI_H
#define RIBFARM_RI_H
/*
 * The RenderMan Interface C API (RISpec 3.2) as implemented by ribfarm: every call writes
 * RIB (ASCII or binary, optionally gzip-compressed) that ribfarm's reader reads back.
 *
 * Source-compatible with RISpec 3.2 programs. Tokens and strings are `const char *` (as in
 * current RenderMan releases) so that C++ programs can pass string literals.
 */

#if defined(__GNUC__)
#define RI_API __attribute__((visibility("default")))
#define RI_PRINTF_FORMAT(fmt, args) __attribute__((format(printf, fmt, args)))
#else
#define RI_API
#define RI_PRINTF_FORMAT(fmt, args)
#endif

#ifdef __cplusplus
extern "C" {
#endif

/* ---- types ------------------------------------------------------------------------------ */

typedef short RtBoolean;
typedef int RtInt;
typedef float RtFloat;
typedef const char *RtToken;
typedef RtFloat RtColor[3];
typedef RtFloat RtPoint[3];
typedef RtFloat RtVector[3];
typedef RtFloat RtNormal[3];
typedef RtFloat RtHpoint[4];
typedef RtFloat RtMatrix[4][4];
typedef RtFloat RtBasis[4][4];
typedef RtFloat RtBound[6];
typedef const char *RtString;
typedef void *RtPointer;
typedef void RtVoid;

typedef RtFloat (*RtFilterFunc)(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth);
typedef RtVoid (*RtErrorHandler)(RtInt code, RtInt severity, RtString message);
typedef RtVoid (*RtProcSubdivFunc)(RtPointer data, RtFloat detail);
typedef RtVoid (*RtProcFreeFunc)(RtPointer data);
typedef RtVoid (*RtArchiveCallback)(RtToken type, const char *format, ...);

typedef RtPointer RtObjectHandle;
typedef RtPointer RtLightHandle;
typedef RtPointer RtContextHandle;

#define RI_FALSE 0
#define RI_TRUE 1
#define RI_INFINITY 1.0e38
#define RI_EPSILON 1.0e-10
#define RI_NULL ((RtToken)0)

/* ---- standard tokens -------------------------------------------------------------------- */

RI_API extern RtToken RI_FRAMEBUFFER, RI_FILE;
RI_API extern RtToken RI_RGB, RI_RGBA, RI_RGBZ, RI_RGBAZ, RI_A, RI_Z, RI_AZ;
RI_API extern RtToken RI_PERSPECTIVE, RI_ORTHOGRAPHIC;
RI_API extern RtToken RI_HIDDEN, RI_PAINT;
RI_API extern RtToken RI_CONSTANT, RI_SMOOTH;
RI_API extern RtToken RI_FLATNESS, RI_FOV;
RI_API extern RtToken RI_AMBIENTLIGHT, RI_POINTLIGHT, RI_DISTANTLIGHT, RI_SPOTLIGHT;
RI_API extern RtToken RI_INTENSITY, RI_LIGHTCOLOR, RI_FROM, RI_TO, RI_CONEANGLE, RI_CONEDELTAANGLE,
    RI_BEAMDISTRIBUTION;
RI_API extern RtToken RI_MATTE, RI_METAL, RI_SHINYMETAL, RI_PLASTIC, RI_PAINTEDPLASTIC;
RI_API extern RtToken RI_KA, RI_KD, RI_KS, RI_ROUGHNESS, RI_KR, RI_TEXTURENAME, RI_SPECULARCOLOR;
RI_API extern RtToken RI_DEPTHCUE, RI_FOG, RI_BUMPY;
RI_API extern RtToken RI_MINDISTANCE, RI_MAXDISTANCE, RI_BACKGROUND, RI_DISTANCE, RI_AMPLITUDE;
RI_API extern RtToken RI_INSIDE, RI_OUTSIDE, RI_LH, RI_RH;
RI_API extern RtToken RI_P, RI_PZ, RI_PW, RI_N, RI_NP, RI_CS, RI_OS, RI_S, RI_T, RI_ST;
RI_API extern RtToken RI_BILINEAR, RI_BICUBIC;
RI_API extern RtToken RI_LINEAR, RI_CUBIC;
RI_API extern RtToken RI_PRIMITIVE, RI_INTERSECTION, RI_UNION, RI_DIFFERENCE;
RI_API extern RtToken RI_WRAP, RI_NOWRAP, RI_PERIODIC, RI_NONPERIODIC, RI_CLAMP, RI_BLACK;
RI_API extern RtToken RI_IGNORE, RI_PRINT, RI_ABORT, RI_HANDLER;
RI_API extern RtToken RI_IDENTIFIER, RI_NAME;
RI_API extern RtToken RI_COMMENT, RI_STRUCTURE, RI_VERBATIM;
RI_API extern RtToken RI_WIDTH, RI_CONSTANTWIDTH;
RI_API extern RtToken RI_CURRENT, RI_WORLD, RI_OBJECT, RI_SHADER, RI_RASTER, RI_NDC, RI_SCREEN, RI_CAMERA,
    RI_EYE;
RI_API extern RtToken RI_ORIGIN;
RI_API extern RtToken RI_CATMULLCLARK, RI_LOOP, RI_HOLE, RI_CREASE, RI_CORNER, RI_INTERPOLATEBOUNDARY;

/* ---- basis matrices --------------------------------------------------------------------- */

RI_API extern RtBasis RiBezierBasis, RiBSplineBasis, RiCatmullRomBasis, RiHermiteBasis, RiPowerBasis;

#define RI_BEZIERSTEP ((RtInt)3)
#define RI_BSPLINESTEP ((RtInt)1)
#define RI_CATMULLROMSTEP ((RtInt)1)
#define RI_HERMITESTEP ((RtInt)2)
#define RI_POWERSTEP ((RtInt)4)

/* ---- errors ----------------------------------------------------------------------------- */

#define RIE_NOERROR 0
#define RIE_NOMEM 1         /* out of memory */
#define RIE_SYSTEM 2        /* miscellaneous system error */
#define RIE_NOFILE 3        /* file nonexistent */
#define RIE_BADFILE 4       /* bad file format */
#define RIE_VERSION 5       /* file version mismatch */
#define RIE_DISKFULL 6      /* target disk is full */
#define RIE_INCAPABLE 11    /* optional RI feature */
#define RIE_UNIMPLEMENT 12  /* unimplemented feature */
#define RIE_LIMIT 13        /* arbitrary program limit */
#define RIE_BUG 14          /* probably a bug in the renderer */
#define RIE_NOTSTARTED 23   /* RiBegin not called */
#define RIE_NESTING 24      /* bad begin-end nesting */
#define RIE_NOTOPTIONS 25   /* invalid state for options */
#define RIE_NOTATTRIBS 26   /* invalid state for attributes */
#define RIE_NOTPRIMS 27     /* invalid state for primitives */
#define RIE_ILLSTATE 28     /* other invalid state */
#define RIE_BADMOTION 29    /* badly formed motion block */
#define RIE_BADSOLID 30     /* badly formed solid block */
#define RIE_BADTOKEN 41     /* invalid token for request */
#define RIE_RANGE 42        /* parameter out of range */
#define RIE_CONSISTENCY 43  /* parameters inconsistent */
#define RIE_BADHANDLE 44    /* bad object/light handle */
#define RIE_NOSHADER 45     /* can't load requested shader */
#define RIE_MISSINGDATA 46  /* required parameters not provided */
#define RIE_SYNTAX 47       /* declare type syntax error */
#define RIE_MATH 61         /* zerodivide, noninvertible matrix, etc. */

#define RIE_INFO 0
#define RIE_WARNING 1
#define RIE_ERROR 2
#define RIE_SEVERE 3

/* The code of the last error reported. */
RI_API extern RtInt RiLastError;

RI_API RtVoid RiErrorHandler(RtErrorHandler handler);
RI_API RtVoid RiErrorIgnore(RtInt code, RtInt severity, RtString message);
RI_API RtVoid RiErrorPrint(RtInt code, RtInt severity, RtString message);
/* Prints the message; on RIE_ERROR and RIE_SEVERE also ends the program with exit(1). */
RI_API RtVoid RiErrorAbort(RtInt code, RtInt severity, RtString message);

/* ---- filters and procedurals ------------------------------------------------------------ */

RI_API RtFloat RiGaussianFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth);
RI_API RtFloat RiBoxFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth);
RI_API RtFloat RiTriangleFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth);
RI_API RtFloat RiCatmullRomFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth);
RI_API RtFloat RiSincFilter(RtFloat x, RtFloat y, RtFloat xwidth, RtFloat ywidth);

RI_API RtVoid RiProcDelayedReadArchive(RtPointer data, RtFloat detail);
RI_API RtVoid RiProcRunProgram(RtPointer data, RtFloat detail);
RI_API RtVoid RiProcDynamicLoad(RtPointer data, RtFloat detail);
RI_API RtVoid RiProcFree(RtPointer data);

/* ---- contexts --------------------------------------------------------------------------- */

/* name: RI_NULL or "-" for standard output, or a file name (a ".gz" ending turns on gzip);
 * "ribfarm://HOST:PORT": streamed to a coordinator's raw RIB port (ribfarm-coordinator
 * --rib-port) as it is written, each frame rendering once the next request has begun; RiEnd
 * reports RIE_SYSTEM with the coordinator's answer when it refused the job, RiBegin RIE_NOFILE
 * when it cannot connect. The port takes the RIB alone: files the RIB reads (ReadArchive,
 * textures, shaders) cannot travel with it and must be inline (RiArchiveBegin) or on the
 * coordinator's side; to send them, write a file and `ribfarm submit` it, which attaches them
 * (docs/operations.md, "The raw RIB port").
 * The encoding is chosen beforehand, for the contexts opened afterwards:
 *   RtString format = "binary", compression = "gzip";
 *   RiOption("rib", "format", &format, "compression", &compression, RI_NULL);
 * (ASCII, uncompressed by default; a pointer to the word itself, &"binary", works too). */
RI_API RtVoid RiBegin(RtToken name);
RI_API RtVoid RiEnd(void);
RI_API RtContextHandle RiGetContext(void);
RI_API RtVoid RiContext(RtContextHandle handle);

RI_API RtToken RiDeclare(RtString name, RtString declaration);

/* ---- frames and options ----------------------------------------------------------------- */

RI_API RtVoid RiFrameBegin(RtInt frame);
RI_API RtVoid RiFrameEnd(void);
RI_API RtVoid RiWorldBegin(void);
RI_API RtVoid RiWorldEnd(void);

RI_API RtVoid RiFormat(RtInt xresolution, RtInt yresolution, RtFloat pixelaspectratio);
RI_API RtVoid RiFrameAspectRatio(RtFloat frameaspectratio);
RI_API RtVoid RiScreenWindow(RtFloat left, RtFloat right, RtFloat bottom, RtFloat top);
RI_API RtVoid RiCropWindow(RtFloat xmin, RtFloat xmax, RtFloat ymin, RtFloat ymax);
RI_API RtVoid RiProjection(RtToken name, ...);
RI_API RtVoid RiProjectionV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiClipping(RtFloat hither, RtFloat yon);
RI_API RtVoid RiClippingPlane(RtFloat x, RtFloat y, RtFloat z, RtFloat nx, RtFloat ny, RtFloat nz);
RI_API RtVoid RiDepthOfField(RtFloat fstop, RtFloat focallength, RtFloat focaldistance);
RI_API RtVoid RiShutter(RtFloat opentime, RtFloat closetime);
RI_API RtVoid RiPixelVariance(RtFloat variation);
RI_API RtVoid RiPixelSamples(RtFloat xsamples, RtFloat ysamples);
RI_API RtVoid RiPixelFilter(RtFilterFunc filterfunc, RtFloat xwidth, RtFloat ywidth);
RI_API RtVoid RiExposure(RtFloat gain, RtFloat gamma);
RI_API RtVoid RiImager(RtToken name, ...);
RI_API RtVoid RiImagerV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiQuantize(RtToken type, RtInt one, RtInt min, RtInt max, RtFloat ditheramplitude);
RI_API RtVoid RiDisplay(RtString name, RtToken type, RtToken mode, ...);
RI_API RtVoid RiDisplayV(RtString name, RtToken type, RtToken mode, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiDisplayChannel(RtToken channel, ...);
RI_API RtVoid RiDisplayChannelV(RtToken channel, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiHider(RtToken type, ...);
RI_API RtVoid RiHiderV(RtToken type, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiColorSamples(RtInt n, RtFloat nRGB[], RtFloat RGBn[]);
RI_API RtVoid RiRelativeDetail(RtFloat relativedetail);
RI_API RtVoid RiOption(RtToken name, ...);
RI_API RtVoid RiOptionV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiCamera(RtToken name, ...);
RI_API RtVoid RiCameraV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);

/* ---- attributes ------------------------------------------------------------------------- */

RI_API RtVoid RiAttributeBegin(void);
RI_API RtVoid RiAttributeEnd(void);
RI_API RtVoid RiColor(RtColor color);
RI_API RtVoid RiOpacity(RtColor color);
RI_API RtVoid RiTextureCoordinates(RtFloat s1, RtFloat t1, RtFloat s2, RtFloat t2, RtFloat s3, RtFloat t3,
                                   RtFloat s4, RtFloat t4);
RI_API RtLightHandle RiLightSource(RtToken name, ...);
RI_API RtLightHandle RiLightSourceV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtLightHandle RiAreaLightSource(RtToken name, ...);
RI_API RtLightHandle RiAreaLightSourceV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiIlluminate(RtLightHandle light, RtBoolean onoff);
RI_API RtVoid RiSurface(RtToken name, ...);
RI_API RtVoid RiSurfaceV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiDisplacement(RtToken name, ...);
RI_API RtVoid RiDisplacementV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiAtmosphere(RtToken name, ...);
RI_API RtVoid RiAtmosphereV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiInterior(RtToken name, ...);
RI_API RtVoid RiInteriorV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiExterior(RtToken name, ...);
RI_API RtVoid RiExteriorV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiShadingRate(RtFloat size);
RI_API RtVoid RiShadingInterpolation(RtToken type);
RI_API RtVoid RiMatte(RtBoolean onoff);
RI_API RtVoid RiBound(RtBound bound);
RI_API RtVoid RiDetail(RtBound bound);
RI_API RtVoid RiDetailRange(RtFloat minvisible, RtFloat lowertransition, RtFloat uppertransition,
                            RtFloat maxvisible);
RI_API RtVoid RiGeometricApproximation(RtToken type, RtFloat value);
RI_API RtVoid RiOrientation(RtToken orientation);
RI_API RtVoid RiReverseOrientation(void);
RI_API RtVoid RiSides(RtInt nsides);
RI_API RtVoid RiAttribute(RtToken name, ...);
RI_API RtVoid RiAttributeV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);

/* ---- transformations -------------------------------------------------------------------- */

RI_API RtVoid RiIdentity(void);
RI_API RtVoid RiTransform(RtMatrix transform);
RI_API RtVoid RiConcatTransform(RtMatrix transform);
RI_API RtVoid RiPerspective(RtFloat fov);
RI_API RtVoid RiTranslate(RtFloat dx, RtFloat dy, RtFloat dz);
RI_API RtVoid RiRotate(RtFloat angle, RtFloat dx, RtFloat dy, RtFloat dz);
RI_API RtVoid RiScale(RtFloat sx, RtFloat sy, RtFloat sz);
RI_API RtVoid RiSkew(RtFloat angle, RtFloat dx1, RtFloat dy1, RtFloat dz1, RtFloat dx2, RtFloat dy2, RtFloat dz2);
RI_API RtVoid RiDeformation(RtToken name, ...);
RI_API RtVoid RiDeformationV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiCoordinateSystem(RtToken space);
RI_API RtVoid RiScopedCoordinateSystem(RtToken space);
RI_API RtVoid RiCoordSysTransform(RtToken space);
/* A RIB stream does not know the renderer's coordinate systems: always returns RI_NULL
 * (the RISpec result for "cannot transform") after reporting RIE_INCAPABLE. */
RI_API RtPoint *RiTransformPoints(RtToken fromspace, RtToken tospace, RtInt n, RtPoint points[]);
RI_API RtVoid RiTransformBegin(void);
RI_API RtVoid RiTransformEnd(void);

/* ---- geometric primitives --------------------------------------------------------------- */

RI_API RtVoid RiPolygon(RtInt nvertices, ...);
RI_API RtVoid RiPolygonV(RtInt nvertices, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiGeneralPolygon(RtInt nloops, RtInt nvertices[], ...);
RI_API RtVoid RiGeneralPolygonV(RtInt nloops, RtInt nvertices[], RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiPointsPolygons(RtInt npolys, RtInt nvertices[], RtInt vertices[], ...);
RI_API RtVoid RiPointsPolygonsV(RtInt npolys, RtInt nvertices[], RtInt vertices[], RtInt n, RtToken tokens[],
                                RtPointer values[]);
RI_API RtVoid RiPointsGeneralPolygons(RtInt npolys, RtInt nloops[], RtInt nvertices[], RtInt vertices[], ...);
RI_API RtVoid RiPointsGeneralPolygonsV(RtInt npolys, RtInt nloops[], RtInt nvertices[], RtInt vertices[], RtInt n,
                                       RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiBasis(RtBasis ubasis, RtInt ustep, RtBasis vbasis, RtInt vstep);
RI_API RtVoid RiPatch(RtToken type, ...);
RI_API RtVoid RiPatchV(RtToken type, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiPatchMesh(RtToken type, RtInt nu, RtToken uwrap, RtInt nv, RtToken vwrap, ...);
RI_API RtVoid RiPatchMeshV(RtToken type, RtInt nu, RtToken uwrap, RtInt nv, RtToken vwrap, RtInt n,
                           RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiNuPatch(RtInt nu, RtInt uorder, RtFloat uknot[], RtFloat umin, RtFloat umax, RtInt nv,
                        RtInt vorder, RtFloat vknot[], RtFloat vmin, RtFloat vmax, ...);
RI_API RtVoid RiNuPatchV(RtInt nu, RtInt uorder, RtFloat uknot[], RtFloat umin, RtFloat umax, RtInt nv,
                         RtInt vorder, RtFloat vknot[], RtFloat vmin, RtFloat vmax, RtInt n, RtToken tokens[],
                         RtPointer values[]);
RI_API RtVoid RiTrimCurve(RtInt nloops, RtInt ncurves[], RtInt order[], RtFloat knot[], RtFloat min[],
                          RtFloat max[], RtInt n[], RtFloat u[], RtFloat v[], RtFloat w[]);
RI_API RtVoid RiSubdivisionMesh(RtToken scheme, RtInt nfaces, RtInt nvertices[], RtInt vertices[], RtInt ntags,
                                RtToken tags[], RtInt nargs[], RtInt intargs[], RtFloat floatargs[], ...);
RI_API RtVoid RiSubdivisionMeshV(RtToken scheme, RtInt nfaces, RtInt nvertices[], RtInt vertices[], RtInt ntags,
                                 RtToken tags[], RtInt nargs[], RtInt intargs[], RtFloat floatargs[], RtInt n,
                                 RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiSphere(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...);
RI_API RtVoid RiSphereV(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n, RtToken tokens[],
                        RtPointer values[]);
RI_API RtVoid RiCone(RtFloat height, RtFloat radius, RtFloat thetamax, ...);
RI_API RtVoid RiConeV(RtFloat height, RtFloat radius, RtFloat thetamax, RtInt n, RtToken tokens[],
                      RtPointer values[]);
RI_API RtVoid RiCylinder(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...);
RI_API RtVoid RiCylinderV(RtFloat radius, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n,
                          RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiHyperboloid(RtPoint point1, RtPoint point2, RtFloat thetamax, ...);
RI_API RtVoid RiHyperboloidV(RtPoint point1, RtPoint point2, RtFloat thetamax, RtInt n, RtToken tokens[],
                             RtPointer values[]);
RI_API RtVoid RiParaboloid(RtFloat rmax, RtFloat zmin, RtFloat zmax, RtFloat thetamax, ...);
RI_API RtVoid RiParaboloidV(RtFloat rmax, RtFloat zmin, RtFloat zmax, RtFloat thetamax, RtInt n,
                            RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiDisk(RtFloat height, RtFloat radius, RtFloat thetamax, ...);
RI_API RtVoid RiDiskV(RtFloat height, RtFloat radius, RtFloat thetamax, RtInt n, RtToken tokens[],
                      RtPointer values[]);
RI_API RtVoid RiTorus(RtFloat majorradius, RtFloat minorradius, RtFloat phimin, RtFloat phimax,
                      RtFloat thetamax, ...);
RI_API RtVoid RiTorusV(RtFloat majorradius, RtFloat minorradius, RtFloat phimin, RtFloat phimax,
                       RtFloat thetamax, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiPoints(RtInt npoints, ...);
RI_API RtVoid RiPointsV(RtInt npoints, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiCurves(RtToken type, RtInt ncurves, RtInt nvertices[], RtToken wrap, ...);
RI_API RtVoid RiCurvesV(RtToken type, RtInt ncurves, RtInt nvertices[], RtToken wrap, RtInt n,
                        RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiBlobby(RtInt nleaf, RtInt ncode, RtInt code[], RtInt nflt, RtFloat flt[], RtInt nstr,
                       RtToken str[], ...);
RI_API RtVoid RiBlobbyV(RtInt nleaf, RtInt ncode, RtInt code[], RtInt nflt, RtFloat flt[], RtInt nstr,
                        RtToken str[], RtInt n, RtToken tokens[], RtPointer values[]);
/* subdivfunc RiProcDelayedReadArchive, RiProcRunProgram or RiProcDynamicLoad (data: an array
 * of 1, 2 and 2 RtStrings) is written as a Procedural request; any other function is called
 * at once with detail RI_INFINITY, inside an attribute block, so its output lands in the RIB.
 * freefunc, if not NULL, is called once the data is no longer needed. */
RI_API RtVoid RiProcedural(RtPointer data, RtBound bound, RtProcSubdivFunc subdivfunc, RtProcFreeFunc freefunc);
RI_API RtVoid RiGeometry(RtToken type, ...);
RI_API RtVoid RiGeometryV(RtToken type, RtInt n, RtToken tokens[], RtPointer values[]);

RI_API RtVoid RiSolidBegin(RtToken operation);
RI_API RtVoid RiSolidEnd(void);
RI_API RtObjectHandle RiObjectBegin(void);
RI_API RtVoid RiObjectEnd(void);
RI_API RtVoid RiObjectInstance(RtObjectHandle handle);

/* ---- motion ----------------------------------------------------------------------------- */

RI_API RtVoid RiMotionBegin(RtInt n, ...);
RI_API RtVoid RiMotionBeginV(RtInt n, RtFloat times[]);
RI_API RtVoid RiMotionEnd(void);

/* ---- texture map utilities -------------------------------------------------------------- */

RI_API RtVoid RiMakeTexture(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap,
                            RtFilterFunc filterfunc, RtFloat swidth, RtFloat twidth, ...);
RI_API RtVoid RiMakeTextureV(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap,
                             RtFilterFunc filterfunc, RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[],
                             RtPointer values[]);
RI_API RtVoid RiMakeBump(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap,
                         RtFilterFunc filterfunc, RtFloat swidth, RtFloat twidth, ...);
RI_API RtVoid RiMakeBumpV(RtString picturename, RtString texturename, RtToken swrap, RtToken twrap,
                          RtFilterFunc filterfunc, RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[],
                          RtPointer values[]);
RI_API RtVoid RiMakeLatLongEnvironment(RtString picturename, RtString texturename, RtFilterFunc filterfunc,
                                       RtFloat swidth, RtFloat twidth, ...);
RI_API RtVoid RiMakeLatLongEnvironmentV(RtString picturename, RtString texturename, RtFilterFunc filterfunc,
                                        RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[],
                                        RtPointer values[]);
RI_API RtVoid RiMakeCubeFaceEnvironment(RtString px, RtString nx, RtString py, RtString ny, RtString pz,
                                        RtString nz, RtString texturename, RtFloat fov, RtFilterFunc filterfunc,
                                        RtFloat swidth, RtFloat twidth, ...);
RI_API RtVoid RiMakeCubeFaceEnvironmentV(RtString px, RtString nx, RtString py, RtString ny, RtString pz,
                                         RtString nz, RtString texturename, RtFloat fov, RtFilterFunc filterfunc,
                                         RtFloat swidth, RtFloat twidth, RtInt n, RtToken tokens[],
                                         RtPointer values[]);
RI_API RtVoid RiMakeShadow(RtString picturename, RtString texturename, ...);
RI_API RtVoid RiMakeShadowV(RtString picturename, RtString texturename, RtInt n, RtToken tokens[],
                            RtPointer values[]);

/* ---- archives --------------------------------------------------------------------------- */

/* type RI_COMMENT ("#text"), RI_STRUCTURE ("##text") or RI_VERBATIM (the text as it is). */
RI_API RtVoid RiArchiveRecord(RtToken type, const char *format, ...) RI_PRINTF_FORMAT(2, 3);
/* Writes a ReadArchive request; the renderer reads the archive, so callback is not called. */
RI_API RtVoid RiReadArchive(RtToken name, RtArchiveCallback callback, ...);
RI_API RtVoid RiReadArchiveV(RtToken name, RtArchiveCallback callback, RtInt n, RtToken tokens[],
                             RtPointer values[]);
RI_API RtVoid RiArchiveBegin(RtToken name, ...);
RI_API RtVoid RiArchiveBeginV(RtToken name, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiArchiveEnd(void);

/* ---- conditionals and resources (RenderMan 3.3 requests) -------------------------------- */

RI_API RtVoid RiIfBegin(RtString condition);
RI_API RtVoid RiElseIf(RtString condition);
RI_API RtVoid RiElse(void);
RI_API RtVoid RiIfEnd(void);
RI_API RtVoid RiResource(RtToken handle, RtToken type, ...);
RI_API RtVoid RiResourceV(RtToken handle, RtToken type, RtInt n, RtToken tokens[], RtPointer values[]);
RI_API RtVoid RiResourceBegin(void);
RI_API RtVoid RiResourceEnd(void);

#ifdef __cplusplus
}
#endif

#endif /* RIBFARM_RI_H */
