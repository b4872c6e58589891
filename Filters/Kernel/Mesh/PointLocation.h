// Placeholder: being written.
#ifndef bezmesh_PointLocation_h
#define bezmesh_PointLocation_h
namespace bezmesh
{
}
#endif
