// Placeholder: being written.
#ifndef bezmesh_PointInCurvedTriangle_h
#define bezmesh_PointInCurvedTriangle_h
namespace bezmesh
{
}
#endif
