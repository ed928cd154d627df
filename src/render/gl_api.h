// The one place the render stage includes OpenGL: core-profile prototypes straight from libOSMesa.
// Private to src/render/; no public header includes it.
#pragma once

#ifndef GL_GLEXT_PROTOTYPES
#define GL_GLEXT_PROTOTYPES 1
#endif
#include <GL/gl.h>
#include <GL/glext.h>
#include <GL/osmesa.h>
