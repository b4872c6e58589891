// Placeholder: being written.
#ifndef bezmesh_OutlineFit_h
#define bezmesh_OutlineFit_h
namespace bezmesh
{
}
#endif
