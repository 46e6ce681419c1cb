// A shared library without dofgraph_plugin_entry: loading it must fail clearly.
extern "C" __attribute__((visibility("default"))) int some_other_symbol() {
  return 1;
}
