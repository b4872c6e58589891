// Template definitions of BezierTriangle.h: being written.
