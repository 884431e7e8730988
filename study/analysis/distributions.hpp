#pragma once
// Student t and Fisher F tail probabilities and quantiles (Boost.Math) that
// answer NaN instead of throwing where the degrees of freedom leave a
// statistic undefined (dof <= 0, NaN input).
namespace triaxcal::study::analysis {

// Two-sided p-value of a t statistic: P(|T| >= |t|), T ~ t(dof).
double t_two_sided_p(double t, double dof);
// The (1 + confidence) / 2 quantile of t(dof): the half-width factor of a
// two-sided confidence interval.
double t_critical(double confidence, double dof);
// Upper-tail p-value of an F statistic: P(F >= f), F ~ F(dof1, dof2).
double f_upper_p(double f, double dof1, double dof2);

}  // namespace triaxcal::study::analysis
