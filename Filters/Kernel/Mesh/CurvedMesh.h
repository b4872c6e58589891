// Placeholder: being written.
#ifndef bezmesh_CurvedMesh_h
#define bezmesh_CurvedMesh_h
namespace bezmesh
{
}
#endif
