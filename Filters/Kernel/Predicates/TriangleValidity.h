// Placeholder: being written.
#ifndef bezmesh_TriangleValidity_h
#define bezmesh_TriangleValidity_h
namespace bezmesh
{
}
#endif
