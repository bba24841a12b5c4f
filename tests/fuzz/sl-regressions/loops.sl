surface s(float a = 1) { float i; for (i = 0; i < 3; i += 1) { if (s > i) break; } Ci = a * color noise(P); }
