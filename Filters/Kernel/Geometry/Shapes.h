// Placeholder: being written.
#ifndef bezmesh_Shapes_h
#define bezmesh_Shapes_h
namespace bezmesh
{
}
#endif
