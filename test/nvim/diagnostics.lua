-- Headless Neovim (0.7.2 built-in LSP client) attaches the Treewright server to a buffer and
-- writes the diagnostics it receives as JSON lines to stdout. Arguments come from the environment:
-- TW_PYTHON (interpreter), TW_FILE (the XML file), TW_ROOT (root_dir).
local python = os.getenv("TW_PYTHON")
local file = os.getenv("TW_FILE")
local root = os.getenv("TW_ROOT")
vim.cmd("edit " .. vim.fn.fnameescape(file))
local buf = vim.api.nvim_get_current_buf()
local id = vim.lsp.start_client({
  name = "treewright",
  cmd = { python, "-m", "treewright", "serve", "--stdio" },
  root_dir = root,
})
if not id then
  io.stdout:write("ERROR start_client failed\n")
  vim.cmd("cquit 2")
end
vim.lsp.buf_attach_client(buf, id)
local got = vim.wait(20000, function() return #vim.diagnostic.get(buf) > 0 end, 20)
if not got then
  io.stdout:write("ERROR no diagnostics within 20 s\n")
  vim.cmd("cquit 3")
end
for _, d in ipairs(vim.diagnostic.get(buf)) do
  io.stdout:write(vim.fn.json_encode({ lnum = d.lnum, col = d.col, severity = d.severity, code = d.code,
    message = d.message, source = d.source }) .. "\n")
end
-- an edit: delete the unknown node's line, and the server must drop its diagnostic
local before = #vim.diagnostic.get(buf)
vim.api.nvim_buf_set_lines(buf, tonumber(os.getenv("TW_DELETE_LINE")), tonumber(os.getenv("TW_DELETE_LINE")) + 1, false, {})
local dropped = vim.wait(20000, function() return #vim.diagnostic.get(buf) < before end, 20)
io.stdout:write("AFTER_EDIT " .. tostring(dropped) .. " " .. #vim.diagnostic.get(buf) .. "\n")
vim.lsp.stop_client(id)
vim.wait(2000, function() return vim.lsp.client_is_stopped(id) end, 20)
vim.cmd("qall!")
