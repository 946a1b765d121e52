// Invalid BCS parameters and activation data give an exception whose message
// names the offending quantity. The messages are ExcMessage texts; they are
// printed with ExceptionBase::print_info(), which gives the message alone
// (what() would add file names and line numbers).
#include <sarcomere/active_laws/bcs_law.h>
#include <sarcomere/active_laws/electrical_command.h>

#include <cmath>
#include <functional>
#include <limits>
#include <sstream>

#include "tests.h"

using namespace sarcomere;

namespace
{
  void
  expect_exception(const std::function<void()> &f)
  {
    try
      {
        f();
        deallog << "no exception" << std::endl;
      }
    catch (const ExceptionBase &e)
      {
        std::ostringstream text;
        e.print_info(text);
        std::string message = text.str();
        message.erase(0, message.find_first_not_of(' '));
        message.erase(message.find_last_not_of("\n ") + 1);
        deallog << message << std::endl;
      }
  }
} // namespace

int
main()
{
  LogInitializer log(6);

  const std::vector<std::pair<double BCSParameters::*, double>> invalid = {
    {&BCSParameters::mu, -1},
    {&BCSParameters::mu, 0},
    {&BCSParameters::Es, 0},
    {&BCSParameters::katp, -35},
    {&BCSParameters::krs, 0},
    {&BCSParameters::sigma0, -1.25e5},
    {&BCSParameters::k0, -1},
    {&BCSParameters::alpha, -0.5},
    {&BCSParameters::n0, 1.5},
    {&BCSParameters::n0, -0.1},
    {&BCSParameters::mu, std::numeric_limits<double>::infinity()}};
  for (const auto &[member, value] : invalid)
    expect_exception([member = member, value = value]() {
      BCSParameters p;
      p.*member = value;
      BCSLaw law(p, BCSTimeScheme::midpoint);
    });

  // Valid parameters: no exception.
  expect_exception([]() { BCSLaw(BCSParameters(), BCSTimeScheme::midpoint); });

  // Activation data.
  expect_exception([]() { check_activation(0.1, 0.9, 0.85); });
  expect_exception([]() { check_activation(0.1, -0.3, 0.85); });
  expect_exception([]() { check_activation(0.1, 0.3, 0); });
  expect_exception([]() {
    check_activation(std::numeric_limits<double>::infinity(), 0.3, 0.85);
  });
  expect_exception([]() { check_activation(0.1, 0.3, 0.85); });

  // A time step <= 0.
  expect_exception([]() {
    const BCSLaw law(BCSParameters(), BCSTimeScheme::backward_euler);
    law.update(BCSState(), 0., {20., 0.}, 0.);
  });

  // A non-finite trial strain: the local solve reports failure.
  try
    {
      const BCSLaw law(BCSParameters(), BCSTimeScheme::midpoint);
      law.update(BCSState(), std::nan(""), {20., 0.}, 1e-3);
      deallog << "NaN strain: no exception" << std::endl;
    }
  catch (const ExcBCSLocalSolveFailed &)
    {
      deallog << "NaN strain: ExcBCSLocalSolveFailed" << std::endl;
    }
}
