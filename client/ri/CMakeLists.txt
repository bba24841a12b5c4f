# RenderMan C API library (to be filled in)
