// Placeholder: being written.
#ifndef bezmesh_Smoothing_h
#define bezmesh_Smoothing_h
namespace bezmesh
{
}
#endif
