#pragma once
// The one place GL is included. Core 3.3 prototypes come from glcorearb.h and resolve against
// GLVND's libOpenGL, which forwards to the current context whether EGL or GLX made it.

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/glcorearb.h>
