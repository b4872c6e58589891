// Placeholder: being written.
#ifndef bezmesh_QuadraticBSpline_h
#define bezmesh_QuadraticBSpline_h
namespace bezmesh
{
}
#endif
