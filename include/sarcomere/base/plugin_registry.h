// Families of interchangeable laws chosen by name in the .prm file (in the
// manner of ASPECT's plugins): each implementation registers its name, a
// description, its parameter declarations and a factory once, with
// SARCOMERE_REGISTER_PLUGIN in its own source file; nothing else changes
// when a law is added.
#ifndef sarcomere_base_plugin_registry_h
#define sarcomere_base_plugin_registry_h

#include <deal.II/base/exceptions.h>

#include <deal.II/base/parameter_handler.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <string>
#include <vector>

namespace sarcomere
{
  using namespace dealii;

  template <typename Interface>
  class PluginRegistry
  {
  public:
    struct Plugin
    {
      std::string                                 name;
      std::string                                 description;
      std::function<void(ParameterHandler &)>     declare_parameters;
      std::function<std::unique_ptr<Interface>()> create;
    };

    // The one registry of this family.
    static PluginRegistry &
    instance()
    {
      static PluginRegistry registry;
      return registry;
    }

    // Called once per implementation at program start (static
    // registration); a name may be registered only once. The plugins are
    // kept in the order of their names, so that the selections and the
    // documentation do not depend on the order of static initialisation
    // (which the order of the sources and the unity batches set).
    bool
    add(Plugin plugin)
    {
      for (const Plugin &known : plugins)
        AssertThrow(known.name != plugin.name,
                    ExcMessage("The name '" + plugin.name +
                               "' is registered twice."));
      const auto at =
        std::find_if(plugins.begin(), plugins.end(), [&](const Plugin &known) {
          return plugin.name < known.name;
        });
      plugins.insert(at, std::move(plugin));
      return true;
    }

    // "a|b|c" for Patterns::Selection, with `first` (if any) first.
    std::string
    pattern(const std::string &first = "") const
    {
      std::string names = first;
      for (const Plugin &plugin : plugins)
        if (plugin.name != first)
          names += (names.empty() ? "" : "|") + plugin.name;
      return names;
    }

    // "name: description" lines, for the documentation of the selection.
    std::string
    descriptions() const
    {
      std::string text;
      for (const Plugin &plugin : plugins)
        text += " " + plugin.name + ": " + plugin.description;
      return text;
    }

    // Each implementation declares its entries in a subsection of its own
    // name, inside the subsection that `prm` is in.
    void
    declare_parameters(ParameterHandler &prm) const
    {
      for (const Plugin &plugin : plugins)
        {
          prm.enter_subsection(plugin.name);
          plugin.declare_parameters(prm);
          prm.leave_subsection();
        }
    }

    // The implementation `name`, which parses its own subsection.
    std::unique_ptr<Interface>
    create(const std::string &name, ParameterHandler &prm) const
    {
      for (const Plugin &plugin : plugins)
        if (plugin.name == name)
          {
            std::unique_ptr<Interface> object = plugin.create();
            prm.enter_subsection(name);
            try
              {
                object->parse_parameters(prm);
              }
            catch (...)
              {
                prm.leave_subsection();
                throw;
              }
            prm.leave_subsection();
            return object;
          }
      AssertThrow(false,
                  ExcMessage("'" + name + "' is not one of " + pattern() +
                             "."));
      return nullptr;
    }

  private:
    std::vector<Plugin> plugins;
  };
} // namespace sarcomere

// Registers `Class` (default-constructible, with a static
// declare_parameters(ParameterHandler &) and a parse_parameters member) as
// the implementation `name` of the family `Interface`.
#define SARCOMERE_CONCATENATE_IMPL(a, b) a##b
#define SARCOMERE_CONCATENATE(a, b) SARCOMERE_CONCATENATE_IMPL(a, b)
#define SARCOMERE_REGISTER_PLUGIN(Interface, Class, name, description)   \
  namespace                                                              \
  {                                                                      \
    const bool SARCOMERE_CONCATENATE(sarcomere_registered_, __LINE__) =  \
      ::sarcomere::PluginRegistry<Interface>::instance().add(            \
        {name, description, &Class::declare_parameters, []() {           \
           return std::unique_ptr<Interface>(std::make_unique<Class>()); \
         }});                                                            \
  }

#endif
