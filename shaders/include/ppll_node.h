// The per-pixel linked list's node, declared once for GLSL (include/ppll.glsl) and C++
// (passes/shared/ppll_node.h): only #defines and comments, which both languages read alike.
// A node is four 32-bit words; a pixel's head and each node's next hold a node index.
#define PPLL_NODE_WORDS 4
#define PPLL_WORD_RED_GREEN 0     /* red and green, half floats (packHalf2x16) */
#define PPLL_WORD_BLUE_WEIGHT 1   /* blue and the node's weight, half floats */
#define PPLL_WORD_DEPTH 2         /* planar view depth in metres, float bits */
#define PPLL_WORD_NEXT 3          /* index of the next node */
#define PPLL_NULL_NODE 0xFFFFFFFFu /* the end of a list, and an empty head */
