// PCL templates instantiated for the SGSoft point type, so it works with pcl::KdTreeFLANN
// like PCL's own feature types do.
#include <pcl_sgsoft/point_types.h>

#include <pcl/kdtree/impl/kdtree_flann.hpp>

template class pcl::KdTreeFLANN<pcl::SGSoftSignature64>;
