"""The machine's data, the bottom layer: its description (joints, struts, widths, as derive/
emits it), the parameters of Table 1, the result types, the paper's study settings and the
package's exceptions. Nothing here runs a kernel."""
