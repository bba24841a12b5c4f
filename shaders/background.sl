/* background: the colour behind everything, where a pixel is not covered (alpha is kept, as
   the C++ background keeps it; RISpec's sets alpha to 1). */
imager background(color bgcolor = 0)
{
  Ci += (1 - alpha) * bgcolor;
}
