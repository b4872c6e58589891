// Placeholder: being written.
#ifndef bezmesh_Refinement_h
#define bezmesh_Refinement_h
namespace bezmesh
{
}
#endif
