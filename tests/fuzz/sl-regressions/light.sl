#define X(a) a + a
#if defined(X)
light l(point from = point "shader" (0,0,0)) { illuminate(from, vector(0,0,1), 0.5) { Cl = X(1) / (L . L); } }
#endif
