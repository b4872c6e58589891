// Placeholder: being written.
#ifndef bezmesh_BoundaryFile_h
#define bezmesh_BoundaryFile_h
namespace bezmesh
{
}
#endif
