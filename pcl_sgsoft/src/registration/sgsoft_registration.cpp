// Explicit instantiations of the SGSoft registration classes for the common point types.
#include <pcl_sgsoft/registration/impl/correspondence_estimation_sgsoft.hpp>
#include <pcl_sgsoft/registration/impl/correspondence_rejection_sgsoft.hpp>

template class pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZ, pcl::PointXYZ>;
template class pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZI, pcl::PointXYZI>;
template class pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZRGB, pcl::PointXYZRGB>;
template class pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointXYZRGBA, pcl::PointXYZRGBA>;
template class pcl::registration::CorrespondenceEstimationSGSoft<pcl::PointNormal, pcl::PointNormal>;
template class pcl::registration::CorrespondenceRejectorSGSoftSimilarity<pcl::SGSoftSignature64>;
