// input_agreement SRC TGT SRC.vts TGT.vts [--model FILE] [--radii R,R,...]: how well each network input channel
// agrees between two shapes at their ground-truth correspondences (Pearson correlation per
// channel), and the Euclidean error (/ sqrt(area), x100) of nearest-neighbour maps built from
// the spectral channels, the local-frame channels and the model's descriptors. A diagnostic for
// discretisation robustness, and of the orientation channels (uncentred correlation and sign
// agreement, since their sign is the point) (for example FAUST_r against FAUST_a). Last, the
// model's map error with one group of input channels held constant, which shows what its
// left-right decision rests on: run by hand. --radii adds the correlation of the odd local-frame
// moments at other radii than the model's (which scale carries left and right between two bodies).
// The centre directions (centreDirections()) are scored too: their means spread to the vertices,
// the sines of matched pairs of centres, the reference-free signed angles at a centre between two
// others, and the sines against other reference directions; for a model that reads them, its
// error without them and with their sines negated.
#include <pcl_sgsoft/descriptors/local_frame_descriptors.h>
#include <complex>
#include <pcl_sgsoft/descriptors/orientation_descriptors.h>
#include <pcl_sgsoft/eval/benchmark_dataset.h>
#include <pcl_sgsoft/eval/sgsoft_method.h>
#include <pcl_sgsoft/mesh/surface_io.h>
#include <pcl_sgsoft/mesh/surface_properties.h>
#include <pcl_sgsoft/model/sgsoft_model.h>

#include <cmath>
#include <iomanip>
#include <iostream>
#include <sstream>

using namespace pcl::sgsoft;

namespace {

/** Columns standardised over the shape, so channels of different scales can share a map. */
DescriptorMatrix
standardised (const DescriptorMatrix& f)
{
  DescriptorMatrix out = f;
  for (int c = 0; c < f.cols (); ++c)
  {
    const float mean = f.col (c).mean ();
    const float sd = std::sqrt ((f.col (c).array () - mean).square ().mean ()) + 1e-6f;
    out.col (c) = (f.col (c).array () - mean) / sd;
  }
  return out;
}

/** Pearson correlation of column \a c of \a fs and \a ft at the ground-truth points. */
double
correlationAtTruth (const DescriptorMatrix& fs, const DescriptorMatrix& ft, int c, const std::vector<int>& gs,
                    const std::vector<int>& gt)
{
  Eigen::VectorXd a (gs.size ()), b (gs.size ());
  for (std::size_t k = 0; k < gs.size (); ++k)
  {
    a[static_cast<Eigen::Index> (k)] = fs (gs[k], c);
    b[static_cast<Eigen::Index> (k)] = ft (gt[k], c);
  }
  a.array () -= a.mean ();
  b.array () -= b.mean ();
  return a.dot (b) / (a.norm () * b.norm () + 1e-12);
}

/** Uncentred correlation of column \a c at the ground-truth points: for pseudo-scalars, whose
 * sign is the point. */
double
uncentredCorrelationAtTruth (const DescriptorMatrix& fs, const DescriptorMatrix& ft, int c, const std::vector<int>& gs,
                             const std::vector<int>& gt)
{
  double sum = 0, norm_s = 0, norm_t = 0;
  for (std::size_t k = 0; k < gs.size (); ++k)
  {
    sum += fs (gs[k], c) * ft (gt[k], c);
    norm_s += fs (gs[k], c) * fs (gs[k], c);
    norm_t += ft (gt[k], c) * ft (gt[k], c);
  }
  return sum / std::sqrt (norm_s * norm_t + 1e-12);
}

double
mapError (const DescriptorMatrix& fs, const DescriptorMatrix& ft, DescriptorMetric metric, const Surface& tgt,
          const std::vector<int>& gs, const std::vector<int>& gt)
{
  DescriptorMatrix q (static_cast<Eigen::Index> (gs.size ()), fs.cols ());
  for (std::size_t k = 0; k < gs.size (); ++k)
    q.row (static_cast<Eigen::Index> (k)) = fs.row (gs[k]);
  const auto nn = exactNearestNeighbours (q, ft, metric);
  const double scale = surfaceScale (tgt);
  double sum = 0;
  for (std::size_t k = 0; k < gs.size (); ++k)
    sum += (tgt.vertices.row (nn.index[k]) - tgt.vertices.row (gt[k])).norm () / scale;
  return 100.0 * sum / static_cast<double> (gs.size ());
}

} // namespace

// Uncentred correlation and sign agreement of paired pseudo-scalars.
struct SignAgreement
{
  double sum = 0, norm_x = 0, norm_y = 0, same = 0, count = 0;
  void
  add (double x, double y)
  {
    sum += x * y;
    norm_x += x * x;
    norm_y += y * y;
    same += (x * y > 0) ? 1 : 0;
    count += 1;
  }
  double correlation () const { return sum / std::sqrt (norm_x * norm_y + 1e-12); }
  double sameSign () const { return same / std::max (count, 1.0); }
};

// Each source centre's ground-truth image, and the target centre nearest it (-1: no image).
static std::vector<int>
matchedCentres (const ShapeInputs& sd, const ShapeInputs& td, int source_vertices, const std::vector<int>& gs,
                const std::vector<int>& gt)
{
  std::vector<int> image (static_cast<std::size_t> (source_vertices), -1);
  for (std::size_t k = 0; k < gs.size (); ++k)
    image[static_cast<std::size_t> (gs[k])] = gt[k];
  std::vector<int> matched;
  for (int c : sd.centres)
  {
    const int v = image[static_cast<std::size_t> (c)];
    matched.push_back (v < 0 ? -1 : td.ungroup.centres (v, 0));
  }
  return matched;
}

// G x G sines of the angle from another reference direction than centreDirections()' to each
// other centre: at each centre, the mean direction towards the others weighted by
// exp(-d / scale), times its resultant length (in [0, 1]) as the reliability.
static DistanceMatrix
sinesAgainstMeanDirection (const ShapeInputs& in, double scale)
{
  const auto& cd = in.centre_directions;
  DistanceMatrix sine = DistanceMatrix::Zero (cd.sine.rows (), cd.sine.cols ());
  for (Eigen::Index a = 0; a < sine.rows (); ++a)
  {
    double zr = 0, zi = 0, wsum = 0;
    for (Eigen::Index b = 0; b < sine.cols (); ++b)
    {
      const double len = std::hypot (cd.cosine (a, b), cd.sine (a, b));
      if (b == a || len <= 0)
        continue;
      const double w = std::exp (-in.centre_distances (a, b) / scale);
      zr += w * cd.cosine (a, b) / len;
      zi += w * cd.sine (a, b) / len;
      wsum += w;
    }
    if (std::hypot (zr, zi) <= 0)
      continue;
    for (Eigen::Index b = 0; b < sine.cols (); ++b)
    {
      const double len = std::hypot (cd.cosine (a, b), cd.sine (a, b));
      if (b != a && len > 0)
        sine (a, b) = (cd.sine (a, b) * zr - cd.cosine (a, b) * zi) / (len * wsum);
    }
  }
  return sine;
}

// Like sinesAgainstMeanDirection, against an axis instead: the mean of the doubled direction
// angles (an axis, defined where directions spread both ways, as on the torso), turned to the
// side of the mean direction, unit reliability.
static DistanceMatrix
sinesAgainstAxis (const ShapeInputs& in)
{
  const auto& cd = in.centre_directions;
  DistanceMatrix sine = DistanceMatrix::Zero (cd.sine.rows (), cd.sine.cols ());
  for (Eigen::Index a = 0; a < sine.rows (); ++a)
  {
    std::complex<double> doubled = 0, mean = 0;
    for (Eigen::Index b = 0; b < sine.cols (); ++b)
    {
      const std::complex<double> z (cd.cosine (a, b), cd.sine (a, b));
      if (b == a || std::abs (z) <= 0)
        continue;
      doubled += (z / std::abs (z)) * (z / std::abs (z));
      mean += z / std::abs (z);
    }
    if (std::abs (doubled) <= 0)
      continue;
    std::complex<double> axis = std::sqrt (doubled / std::abs (doubled));
    if ((mean * std::conj (axis)).real () < 0)
      axis = -axis;
    for (Eigen::Index b = 0; b < sine.cols (); ++b)
    {
      const std::complex<double> z (cd.cosine (a, b), cd.sine (a, b));
      if (b != a && std::abs (z) > 0)
        sine (a, b) = static_cast<float> ((z / std::abs (z) * std::conj (axis)).imag ());
    }
  }
  return sine;
}

// The centre directions of pairs of centres matched through the ground truth (sd, td: inputs
// with them): their sines against centreDirections()' reference and against others; the
// reference-free signed angle at a centre between two others within 0.3 (sin(phi_c - phi_b));
// and the centres whose row of sines disagrees (their reference turned round between the shapes).
static void
printPairAgreement (const ShapeInputs& sd, const ShapeInputs& td, int source_vertices, const std::vector<int>& gs,
                    const std::vector<int>& gt)
{
  const std::vector<int> matched = matchedCentres (sd, td, source_vertices, gs, gt);
  const auto valid = [&] (std::size_t a, std::size_t b) {
    return a != b && matched[a] >= 0 && matched[b] >= 0 && matched[a] != matched[b];
  };
  const auto pairSines = [&] (const DistanceMatrix& xs, const DistanceMatrix& ys) {
    SignAgreement agreement;
    for (std::size_t a = 0; a < matched.size (); ++a)
      for (std::size_t b = 0; b < matched.size (); ++b)
        if (valid (a, b))
          agreement.add (xs (static_cast<Eigen::Index> (a), static_cast<Eigen::Index> (b)), ys (matched[a], matched[b]));
    return agreement;
  };
  const auto& cs = sd.centre_directions;
  const auto& ct = td.centre_directions;
  const SignAgreement sines = pairSines (cs.sine, ct.sine);
  std::cout << "centre-direction sines of matched pairs of centres: uncentred correlation " << sines.correlation ()
            << ", same sign " << sines.sameSign () << "\n";

  SignAgreement angles;
  int rows_reversed = 0, rows = 0;
  for (std::size_t a = 0; a < matched.size (); ++a)
  {
    if (matched[a] < 0)
      continue;
    const auto ia = static_cast<Eigen::Index> (a);
    const int ta = matched[a];
    SignAgreement row;
    for (std::size_t b = 0; b < matched.size (); ++b)
    {
      if (!valid (a, b))
        continue;
      const auto ib = static_cast<Eigen::Index> (b);
      const int tb = matched[b];
      row.add (cs.sine (ia, ib), ct.sine (ta, tb));
      if (sd.centre_distances (ia, ib) > 0.3)
        continue;
      for (std::size_t c = 0; c < b; ++c)
      {
        const auto ic = static_cast<Eigen::Index> (c);
        if (!valid (a, c) || sd.centre_distances (ia, ic) > 0.3)
          continue;
        const int tc = matched[c];
        angles.add (cs.sine (ia, ic) * cs.cosine (ia, ib) - cs.cosine (ia, ic) * cs.sine (ia, ib),
                    ct.sine (ta, tc) * ct.cosine (ta, tb) - ct.cosine (ta, tc) * ct.sine (ta, tb));
      }
    }
    ++rows;
    rows_reversed += row.sum < 0 ? 1 : 0;
  }
  std::cout << "centre-direction signed angles between two other centres within 0.3 (reference-free): "
            << "uncentred correlation " << angles.correlation () << ", same sign " << angles.sameSign ()
            << "; centres whose row of sines disagrees: " << rows_reversed << " of " << rows << "\n";
  // By the reliability of the row's reference (the length of its (cosine, sine)): 0.5 is the
  // median's.
  for (const bool reliable : {true, false})
  {
    SignAgreement part;
    for (std::size_t a = 0; a < matched.size (); ++a)
      for (std::size_t b = 0; b < matched.size (); ++b)
      {
        const auto ia = static_cast<Eigen::Index> (a), ib = static_cast<Eigen::Index> (b);
        if (valid (a, b) && (std::hypot (cs.cosine (ia, ib), cs.sine (ia, ib)) > 0.5) == reliable)
          part.add (cs.sine (ia, ib), ct.sine (matched[a], matched[b]));
      }
    std::cout << "  sines of rows whose reference reliability is " << (reliable ? "above" : "below")
              << " 0.5: uncentred correlation " << part.correlation () << ", same sign " << part.sameSign () << " ("
              << static_cast<long> (part.count) << " pairs)\n";
  }
  // At each centre, the mean over the others of the sine at the OTHER centre towards it (how the
  // rest of the body sees it: on which side), weighted by exp(-d / scale); against the mean of its
  // own sines towards the others.
  for (double scale : {0.2, 0.4, 0.8})
  {
    SignAgreement seen, own;
    const auto means = [scale] (const ShapeInputs& in, int a, bool transposed) {
      double sum = 0, weights = 0;
      for (Eigen::Index b = 0; b < in.centre_distances.rows (); ++b)
        if (b != a)
        {
          const double w = std::exp (-in.centre_distances (a, b) / scale);
          sum += w * (transposed ? in.centre_directions.sine (b, a) : in.centre_directions.sine (a, b));
          weights += w;
        }
      return sum / weights;
    };
    for (std::size_t a = 0; a < matched.size (); ++a)
      if (matched[a] >= 0)
      {
        seen.add (means (sd, static_cast<int> (a), true), means (td, matched[a], true));
        own.add (means (sd, static_cast<int> (a), false), means (td, matched[a], false));
      }
    std::cout << "  per-centre mean sine at scale " << scale << ", seen from the others: uncentred correlation "
              << seen.correlation () << ", same sign " << seen.sameSign () << "; its own: " << own.correlation ()
              << ", " << own.sameSign () << "\n";
  }
  const SignAgreement axis = pairSines (sinesAgainstAxis (sd), sinesAgainstAxis (td));
  std::cout << "  sines against the axis of the directions: uncentred correlation " << axis.correlation ()
            << ", same sign " << axis.sameSign () << "\n";
  for (double scale : {0.05, 0.1, 0.2, 0.4})
  {
    const SignAgreement other = pairSines (sinesAgainstMeanDirection (sd, scale), sinesAgainstMeanDirection (td, scale));
    std::cout << "  sines against the mean direction at scale " << scale << ": uncentred correlation "
              << other.correlation () << ", same sign " << other.sameSign () << "\n";
  }
}

int
main (int argc, char** argv)
{
  if (argc < 5)
  {
    std::cerr << "usage: input_agreement SRC TGT SRC.vts TGT.vts [--model FILE] [--radii R,R,...]\n";
    return 2;
  }
  std::string model_path = defaultModelPath ();
  std::vector<double> extra_radii;
  try
  {
    for (int i = 5; i < argc; i += 2)
    {
      const std::string a = argv[i];
      if (i + 1 >= argc || (a != "--model" && a != "--radii"))
        throw std::invalid_argument ("unknown or incomplete argument " + a);
      if (a == "--model")
        model_path = argv[i + 1];
      else
      {
        std::stringstream list (argv[i + 1]);
        for (std::string r; std::getline (list, r, ',');)
          extra_radii.push_back (std::stod (r));
      }
    }
    const auto model = SGSoftModel::load (model_path);
    const Surface src = loadSurface (argv[1]), tgt = loadSurface (argv[2]);
    const auto gs = readVts (argv[3]), gt = readVts (argv[4]);
    const auto& options = model->config ().inputs;
    const auto si = computeShapeInputs (src, options), ti = computeShapeInputs (tgt, options);
    const int spectral = options.spectral.hks_scales + options.spectral.wks_energies;
    std::cout << std::fixed << std::setprecision (3) << "channel correlation at ground truth:\n";
    for (int c = 0; c < si.features.cols (); ++c)
      std::cout << (c < spectral ? "  spectral " : "  local ") << c << ": "
                << correlationAtTruth (si.features, ti.features, c, gs, gt) << "\n";
    if (!extra_radii.empty ())
    {
      LocalFrameOptions at = options.local;
      at.radii = extra_radii;
      Surface s_unit = src, t_unit = tgt; // the radii are in units of sqrt(area)
      normalizeToUnitArea (s_unit);
      normalizeToUnitArea (t_unit);
      const DescriptorMatrix ls = localFrameDescriptors (s_unit, at), lt = localFrameDescriptors (t_unit, at);
      std::cout << "odd local-frame moments (positions";
      for (int k : kLocalFrameOddMoments)
        std::cout << " " << k;
      std::cout << ") at other radii, correlation at ground truth:\n";
      for (std::size_t r = 0; r < extra_radii.size (); ++r)
      {
        std::cout << "  radius " << extra_radii[r] << ":";
        for (int k : kLocalFrameOddMoments)
          std::cout << " " << correlationAtTruth (ls, lt, kLocalFrameValuesPerRadius * static_cast<int> (r) + k, gs, gt);
        std::cout << "\n";
      }
    }
    // The handedness channels (defaultOrientationPairs), whether or not the model uses them.
    const auto pairs = defaultOrientationPairs (options.spectral.hks_scales, options.spectral.wks_energies);
    const DescriptorMatrix os = orientationDescriptors (src, si.features.leftCols (spectral), pairs);
    const DescriptorMatrix ot = orientationDescriptors (tgt, ti.features.leftCols (spectral), pairs);
    for (int c = 0; c < os.cols (); ++c)
      std::cout << "  orientation [" << pairs.pairs[static_cast<std::size_t> (c)].first << ", "
                << pairs.pairs[static_cast<std::size_t> (c)].second
                << "]: " << uncentredCorrelationAtTruth (os, ot, c, gs, gt) << "\n";
    DescriptorMatrix spectral_orientation_s (os.rows (), spectral + os.cols ()), spectral_orientation_t (ot.rows (), spectral + ot.cols ());
    spectral_orientation_s << si.features.leftCols (spectral), os;
    spectral_orientation_t << ti.features.leftCols (spectral), ot;
    // Patches are a fixed number of nearest vertices, so their size follows the local density:
    // the mean and spread of the distance to each patch's farthest member show how much.
    auto patchRadius = [] (const ShapeInputs& in) {
      const Eigen::VectorXf r = in.group_distances.rowwise ().maxCoeff ();
      const float mean = r.mean ();
      return std::make_pair (mean, std::sqrt ((r.array () - mean).square ().mean ()));
    };
    // The centre directions' means (whether or not the model uses them), spread to the vertices as
    // the network spreads tokens: uncentred correlation at ground truth, since the sines' sign
    // is the point.
    {
      ShapeInputOptions with = options;
      with.centre_directions = true;
      ShapeInputs sd = si, td = ti;
      completeShapeInputs (src, with, sd);
      completeShapeInputs (tgt, with, td);
      auto perVertex = [] (const ShapeInputs& in) {
        const auto& u = in.ungroup;
        DescriptorMatrix v = DescriptorMatrix::Zero (u.centres.rows (), in.centre_directions.means.cols ());
        for (Eigen::Index i = 0; i < u.centres.rows (); ++i)
          for (Eigen::Index k = 0; k < u.centres.cols (); ++k)
            v.row (i) += u.weights (i, k) * in.centre_directions.means.row (u.centres (i, k));
        return v;
      };
      const DescriptorMatrix ms = perVertex (sd), mt = perVertex (td);
      std::cout << "centre-direction means (cosine, sine per scale), uncentred correlation at ground truth:";
      for (int c = 0; c < ms.cols (); ++c)
        std::cout << " " << uncentredCorrelationAtTruth (ms, mt, c, gs, gt);
      std::cout << "\n";
      printPairAgreement (sd, td, src.numVertices (), gs, gt);
    }
    const auto rs = patchRadius (si), rt = patchRadius (ti);
    std::cout << "patch radius (farthest member, units of sqrt(area)), mean / sd: source " << rs.first << " / "
              << rs.second << ", target " << rt.first << " / " << rt.second << "\n";
    const auto fs = standardised (si.features), ft = standardised (ti.features);
    const int local = static_cast<int> (fs.cols ()) - spectral;
    std::cout << "euclidean map error x100 (proxy for the geodesic one):\n"
              << "  spectral channels: "
              << mapError (fs.leftCols (spectral), ft.leftCols (spectral), DescriptorMetric::Euclidean, tgt, gs, gt) << "\n"
              << "  local-frame channels: "
              << mapError (fs.rightCols (local), ft.rightCols (local), DescriptorMetric::Euclidean, tgt, gs, gt) << "\n"
              << "  spectral + orientation channels: "
              << mapError (standardised (spectral_orientation_s), standardised (spectral_orientation_t),
                           DescriptorMetric::Euclidean, tgt, gs, gt) << "\n"
              << "  all inputs: " << mapError (fs, ft, DescriptorMetric::Euclidean, tgt, gs, gt) << "\n"
              << "  model descriptors: "
              << mapError (model->describe (si), model->describe (ti), DescriptorMetric::Cosine, tgt, gs, gt) << "\n";
    // Which inputs the model's left-right decision rests on: the map error with one group of
    // channels replaced by its mean over the two shapes.
    const Eigen::RowVectorXf mean = 0.5f * (si.features.colwise ().mean () + ti.features.colwise ().mean ());
    const int local_end = spectral + localFrameDescriptorSize (options.local);
    auto range = [] (int first, int end) {
      std::vector<int> columns;
      for (int c = first; c < end; ++c)
        columns.push_back (c);
      return columns;
    };
    // The local-frame moments odd in the frame's third axis (the ones a reflection negates),
    // at the radii below \a radius_end.
    auto odd_moments = [&] (int radius_end) {
      std::vector<int> columns;
      for (int r = 0; r < radius_end; ++r)
        for (int k : kLocalFrameOddMoments)
          columns.push_back (spectral + kLocalFrameValuesPerRadius * r + k);
      return columns;
    };
    const int radii = static_cast<int> (options.local.radii.size ());
    const std::vector<std::pair<std::string, std::vector<int>>> held{
        {"the odd local-frame moments", odd_moments (radii)},
        {"the odd local-frame moments below the largest radius", odd_moments (radii - 1)},
        {"the spectral channels", range (0, spectral)},
        {"the local-frame channels", range (spectral, local_end)},
        {"the orientation channels", range (local_end, static_cast<int> (si.features.cols ()))}};
    for (const auto& [name, columns] : held)
    {
      ShapeInputs s2 = si, t2 = ti;
      for (ShapeInputs* in : {&s2, &t2})
        for (int c : columns)
          in->features.col (c).setConstant (mean[c]);
      std::cout << "  model descriptors without " << name << ": "
                << mapError (model->describe (s2), model->describe (t2), DescriptorMetric::Cosine, tgt, gs, gt) << "\n";
    }
    // A model that reads centre directions: without them (all zero, as where the reference
    // direction is unreliable), and with only their sines negated (their left-right reading
    // reversed, all else kept).
    if (options.centre_directions)
    {
      ShapeInputs s2 = si, t2 = ti, s3 = si, t3 = ti;
      for (ShapeInputs* in : {&s2, &t2})
      {
        in->centre_directions.cosine.setZero ();
        in->centre_directions.sine.setZero ();
        in->centre_directions.means.setZero ();
        in->centre_directions.seen_means.setZero ();
      }
      for (ShapeInputs* in : {&s3, &t3})
        in->centre_directions.mirror ();
      std::cout << "  model descriptors without the centre directions: "
                << mapError (model->describe (s2), model->describe (t2), DescriptorMetric::Cosine, tgt, gs, gt) << "\n"
                << "  model descriptors with the centre-direction sines negated: "
                << mapError (model->describe (s3), model->describe (t3), DescriptorMetric::Cosine, tgt, gs, gt) << "\n";
    }
  }
  catch (const std::exception& e)
  {
    std::cerr << "input_agreement: " << e.what () << "\n";
    return 1;
  }
  return 0;
}
