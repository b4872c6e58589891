// Placeholder: being written.
#ifndef bezmesh_Triangulate_h
#define bezmesh_Triangulate_h
namespace bezmesh
{
}
#endif
