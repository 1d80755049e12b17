// Explicit instantiations of pcl::SGSoftFeatureEstimation for the common point types,
// so users do not compile the implementation (PCL_NO_PRECOMPILE gives the template instead).
#include <pcl_sgsoft/features/impl/sgsoft_feature.hpp>

template class pcl::SGSoftFeatureEstimation<pcl::PointXYZ, pcl::SGSoftSignature64>;
template class pcl::SGSoftFeatureEstimation<pcl::PointXYZI, pcl::SGSoftSignature64>;
template class pcl::SGSoftFeatureEstimation<pcl::PointXYZRGB, pcl::SGSoftSignature64>;
template class pcl::SGSoftFeatureEstimation<pcl::PointXYZRGBA, pcl::SGSoftSignature64>;
template class pcl::SGSoftFeatureEstimation<pcl::PointNormal, pcl::SGSoftSignature64>;
